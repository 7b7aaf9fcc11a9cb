/* bouncing: a ball dropped from h = 1 m that bounces with restitution e until it rests, the
 * Reference FMUs' BouncingBall written anew. The flight between bounces is integrated in
 * closed form and every bounce is located exactly inside the step (a state event), so the
 * history depends on the step sizes only, never on the importer's time arithmetic.
 * Value references: 0 h (m), 1 v (m/s), 2 g (m/s², fixed), 3 e (tunable), 4 bounces
 * (Integer, discrete), 5 v_min (m/s, fixed: slower than this after a bounce, the ball rests). */
#include <math.h>
#include <stdio.h>

#include "model.h"

struct Model { double h, v, g, e, v_min; long long bounces; int resting; };

const char *const MODEL_TOKEN = "{5b2f7d0e-conformance-bouncing}";
size_t model_state_size(void) { return sizeof(Model); }

int model_reset(Instance *instance) {
    Model *m = instance->model;
    *m = (Model){.h = 1, .v = 0, .g = -9.81, .e = 0.7, .v_min = 0.1};
    return 0;
}
int model_exit_initialization(Instance *instance) { (void)instance; return 0; }
int model_count(unsigned vr) { return vr <= 5; }

static double *real(Model *m, unsigned vr) {
    switch (vr) {
    case 0: return &m->h;
    case 1: return &m->v;
    case 2: return &m->g;
    case 3: return &m->e;
    case 5: return &m->v_min;
    }
    return NULL;
}

int model_get(Instance *instance, unsigned vr, int index, Value *value) {
    Model *m = instance->model;
    if (vr == 4 && index == 0) { value->integer = m->bounces; return 0; }
    double *x = index == 0 ? real(m, vr) : NULL;
    if (!x) { snprintf(instance->message, TEXT, "bouncing: no variable %u", vr); return -1; }
    value->real = *x;
    return 0;
}

int model_set(Instance *instance, unsigned vr, int index, const Value *value) {
    Model *m = instance->model;
    double *x = index == 0 && vr != 0 && vr != 1 ? real(m, vr) : NULL;
    if (!x) { snprintf(instance->message, TEXT, "bouncing: %u cannot be set", vr); return -1; }
    *x = value->real;
    return 0;
}

int model_step(Instance *instance, double h) {
    Model *m = instance->model;
    double left = h;
    while (left > 0 && !m->resting) {
        /* The positive root of h + v·t + g·t²/2 = 0 (g < 0): the time to the next impact. */
        double impact = (-m->v - sqrt(m->v * m->v - 2 * m->g * m->h)) / m->g;
        if (!(impact < left)) {
            m->h += m->v * left + 0.5 * m->g * left * left;
            m->v += m->g * left;
            break;
        }
        m->v = -m->e * (m->v + m->g * impact);
        m->h = 0;
        m->bounces++;
        left -= impact;
        if (m->v < m->v_min) { m->resting = 1; m->v = 0; }
    }
    instance->time += h;
    return 0;
}
