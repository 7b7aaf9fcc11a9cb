/* resource: reads the file y.txt from the FMU's resource folder when instantiated and
 * outputs its first character's code, the Reference FMUs' Resource written anew. The file
 * name is an fixed String parameter, so a missing file names itself.
 * Value references: 0 y (Integer output, constant after initialization), 1 file (String,
 * fixed, start "y.txt"). */
#include <stdio.h>
#include <string.h>

#include "model.h"

struct Model { long long y; char file[TEXT]; };

const char *const MODEL_TOKEN = "{5b2f7d0e-conformance-resource}";
size_t model_state_size(void) { return sizeof(Model); }

int model_reset(Instance *instance) {
    strcpy(instance->model->file, "y.txt");
    instance->model->y = 0;
    return 0;
}

int model_exit_initialization(Instance *instance) {
    Model *m = instance->model;
    char path[sizeof instance->resources + TEXT];
    snprintf(path, sizeof path, "%s%s", instance->resources, m->file);
    FILE *f = fopen(path, "rb");
    int c = f ? fgetc(f) : EOF;
    if (f) fclose(f);
    if (c == EOF) {
        snprintf(instance->message, TEXT, "resource: cannot read a character from %.200s", path);
        return -1;
    }
    m->y = c;
    return 0;
}
int model_count(unsigned vr) { return vr <= 1; }

int model_get(Instance *instance, unsigned vr, int index, Value *value) {
    switch (index ? 99 : vr) {
    case 0: value->integer = instance->model->y; return 0;
    case 1: value->string = instance->model->file; return 0;
    }
    snprintf(instance->message, TEXT, "resource: no variable %u", vr);
    return -1;
}

int model_set(Instance *instance, unsigned vr, int index, const Value *value) {
    if (vr == 1 && index == 0 && value->string && strlen(value->string) < TEXT) {
        strcpy(instance->model->file, value->string);
        return 0;
    }
    snprintf(instance->message, TEXT, "resource: %u cannot be set", vr);
    return -1;
}

int model_step(Instance *instance, double h) {
    instance->time += h;
    return 0;
}
