/* The floor for scripts/bench: a minimal hand-written exact stepper with the same call
 * pattern as QuarterCar.so (fmi2SetReal, fmi2DoStep, fmi2GetReal through function pointers)
 * and one precomputed N x N matrix-vector product per step, N the number of states of the
 * configuration measured. Built as its own shared library so calls cost what they cost an
 * importer. */
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#define MAX_STATES 32

typedef struct {
    int n;
    double phi[MAX_STATES * MAX_STATES];
    double x[MAX_STATES];
    double input;
    double time;
} Floor;

void *floor_new(int n, double h) {
    Floor *f = calloc(1, sizeof(Floor));
    f->n = n;
    /* A contraction with the sparsity of nothing: every entry used, as in a dense exp(A h). */
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            f->phi[i * n + j] = (i == j ? 0.999 : 1e-4 / (1 + i + j)) * (h > 0 ? 1.0 : 0.0);
    return f;
}

void floor_free(void *p) { free(p); }

int fmi2SetReal(void *c, const unsigned *vr, size_t nvr, const double *value) {
    Floor *f = c;
    if (!f || (nvr && (!vr || !value))) return 3;
    for (size_t i = 0; i < nvr; i++) f->input = value[i];
    return 0;
}

int fmi2DoStep(void *c, double t, double h, int no_prior) {
    Floor *f = c;
    (void)no_prior;
    if (!f || !(h > 0)) return 3;
    double next[MAX_STATES];
    int n = f->n;
    f->x[n - 1] = f->input;
    for (int i = 0; i < n; i++) {
        double sum = 0;
        const double *row = f->phi + i * n;
        for (int j = 0; j < n; j++) sum += row[j] * f->x[j];
        next[i] = sum;
    }
    memcpy(f->x, next, sizeof(double) * n);
    f->time = t + h;
    return 0;
}

int fmi2GetReal(void *c, const unsigned *vr, size_t nvr, double *value) {
    Floor *f = c;
    if (!f || (nvr && (!vr || !value))) return 3;
    for (size_t i = 0; i < nvr; i++) value[i] = f->x[vr[i] % f->n];
    return 0;
}
