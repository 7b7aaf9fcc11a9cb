/* source: outputs of every type that change at every step, to drive a chain of
 * feedthrough units. After step k (k = 0 at the start): Real sin(3·time), Integer k,
 * Boolean k odd, String "step k", Enumeration 1 + k mod 3, FMI 3.0 Binary {k mod 256, 0xAB}.
 * Value references as feedthrough's outputs: Real 1, Integer 3, Boolean 5, String 7,
 * Enumeration 9, Binary 12. */
#include <math.h>
#include <stdio.h>

#include "model.h"

struct Model { long long k; char text[TEXT]; unsigned char bytes[2]; };

const char *const MODEL_TOKEN = "{5b2f7d0e-conformance-source}";
size_t model_state_size(void) { return sizeof(Model); }

int model_reset(Instance *instance) { instance->model->k = 0; return 0; }
int model_exit_initialization(Instance *instance) { (void)instance; return 0; }
int model_count(unsigned vr) { return vr == 1 || vr == 3 || vr == 5 || vr == 7 || vr == 9 || vr == 12; }

int model_get(Instance *instance, unsigned vr, int index, Value *value) {
    Model *m = instance->model;
    switch (index ? 99 : vr) {
    case 1: value->real = sin(3 * instance->time); return 0;
    case 3: value->integer = m->k; return 0;
    case 5: value->integer = m->k % 2; return 0;
    case 7:
        snprintf(m->text, TEXT, "step %lld", m->k);
        value->string = m->text;
        return 0;
    case 9: value->integer = 1 + m->k % 3; return 0;
    case 12:
        m->bytes[0] = (unsigned char)(m->k % 256);
        m->bytes[1] = 0xAB;
        value->binary = m->bytes;
        value->size = 2;
        return 0;
    }
    snprintf(instance->message, TEXT, "source: no variable %u", vr);
    return -1;
}

int model_set(Instance *instance, unsigned vr, int index, const Value *value) {
    (void)index; (void)value;
    snprintf(instance->message, TEXT, "source: %u cannot be set", vr);
    return -1;
}

int model_step(Instance *instance, double h) {
    instance->model->k++;
    instance->time += h;
    return 0;
}
