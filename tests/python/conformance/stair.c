/* stair: a counter that steps up at every multiple of `period` (time events inside the
 * communication step) and asks to end the simulation when it reaches `stop_at`, the
 * Reference FMUs' Stair written anew. The stop falls inside a step: the FMU's time (FMI 2.0
 * lastSuccessfulTime, FMI 3.0 lastSuccessfulTime) is then the event's time.
 * Value references: 0 counter (Integer output, discrete), 1 period (s, fixed), 2 stop_at
 * (Integer, fixed). */
#include <stdio.h>

#include "model.h"

struct Model { long long counter, stop_at; double period; };

const char *const MODEL_TOKEN = "{5b2f7d0e-conformance-stair}";
size_t model_state_size(void) { return sizeof(Model); }

int model_reset(Instance *instance) {
    *instance->model = (Model){.counter = 0, .stop_at = 7, .period = 0.25};
    return 0;
}
int model_exit_initialization(Instance *instance) {
    if (instance->model->period > 0) return 0;
    snprintf(instance->message, TEXT, "stair: period %g is not positive", instance->model->period);
    return -1;
}
int model_count(unsigned vr) { return vr <= 2; }

int model_get(Instance *instance, unsigned vr, int index, Value *value) {
    Model *m = instance->model;
    switch (index ? 99 : vr) {
    case 0: value->integer = m->counter; return 0;
    case 1: value->real = m->period; return 0;
    case 2: value->integer = m->stop_at; return 0;
    }
    snprintf(instance->message, TEXT, "stair: no variable %u", vr);
    return -1;
}

int model_set(Instance *instance, unsigned vr, int index, const Value *value) {
    Model *m = instance->model;
    switch (index ? 99 : vr) {
    case 1: m->period = value->real; return 0;
    case 2: m->stop_at = value->integer; return 0;
    }
    snprintf(instance->message, TEXT, "stair: %u cannot be set", vr);
    return -1;
}

int model_step(Instance *instance, double h) {
    Model *m = instance->model;
    double end = instance->time + h;
    /* Events at k·period (k ≥ 1), to a rounding of the sum of the steps. */
    while ((m->counter + 1) * m->period <= end + 1e-9 * h) {
        m->counter++;
        if (m->counter >= m->stop_at) {
            instance->time = m->counter * m->period;
            instance->terminate = 1;
            return 1;
        }
    }
    instance->time = end;
    return 0;
}
