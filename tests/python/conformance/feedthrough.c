/* feedthrough: every input passed to its output in the same instant (direct feedthrough),
 * of every type: the Reference FMUs' Feedthrough written anew. A fixed String parameter
 * `label` prefixes the String output, so a parameter of that type shows too.
 * Value references (input, output): Real 0, 1; Integer 2, 3; Boolean 4, 5; String 6, 7;
 * Enumeration (items 1..3) 8, 9; String parameter label 10; FMI 3.0 Binary 11, 12. */
#include <stdio.h>
#include <string.h>

#include "model.h"

struct Model {
    double real;
    long long integer, boolean, enumeration;
    char string[TEXT], label[TEXT], out[2 * TEXT + 2];
    unsigned char binary[TEXT];
    size_t size;
};

const char *const MODEL_TOKEN = "{5b2f7d0e-conformance-feedthrough}";
size_t model_state_size(void) { return sizeof(Model); }

int model_reset(Instance *instance) {
    Model *m = instance->model;
    memset(m, 0, sizeof *m);
    m->enumeration = 1;
    strcpy(m->label, "ft");
    return 0;
}
int model_exit_initialization(Instance *instance) { (void)instance; return 0; }
int model_count(unsigned vr) { return vr <= 12; }

int model_get(Instance *instance, unsigned vr, int index, Value *value) {
    Model *m = instance->model;
    switch (index ? 99 : vr) {
    case 0: case 1: value->real = m->real; return 0;
    case 2: case 3: value->integer = m->integer; return 0;
    case 4: case 5: value->integer = m->boolean; return 0;
    case 6: value->string = m->string; return 0;
    case 7:
        snprintf(m->out, sizeof m->out, "%s:%s", m->label, m->string);
        value->string = m->out;
        return 0;
    case 8: case 9: value->integer = m->enumeration; return 0;
    case 10: value->string = m->label; return 0;
    case 11: case 12: value->binary = m->binary; value->size = m->size; return 0;
    }
    snprintf(instance->message, TEXT, "feedthrough: no variable %u", vr);
    return -1;
}

int model_set(Instance *instance, unsigned vr, int index, const Value *value) {
    Model *m = instance->model;
    switch (index ? 99 : vr) {
    case 0: m->real = value->real; return 0;
    case 2: m->integer = value->integer; return 0;
    case 4: m->boolean = value->integer != 0; return 0;
    case 6: case 10:
        if (!value->string || strlen(value->string) >= TEXT) break;
        strcpy(vr == 6 ? m->string : m->label, value->string);
        return 0;
    case 8:
        if (value->integer < 1 || value->integer > 3) break;
        m->enumeration = value->integer;
        return 0;
    case 11:
        if (value->size > TEXT) break;
        if (value->size) memcpy(m->binary, value->binary, value->size);
        m->size = value->size;
        return 0;
    }
    snprintf(instance->message, TEXT, "feedthrough: cannot set %u to that value", vr);
    return -1;
}

int model_step(Instance *instance, double h) {
    instance->time += h;
    return 0;
}
