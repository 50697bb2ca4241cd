/* scripts/bench's harness: times QuarterCar.so through its C ABI exactly as an importer calls
 * it (set input, fmi2DoStep, get outputs), beside the floor stepper of floor.c with the same
 * call pattern and number of states, in the same run. Prints medians of several runs. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void *(*instantiate_t)(const char *, int, const char *, const char *, const void *, int, int);
typedef int (*component_t)(void *);
typedef void (*free_t)(void *);
typedef int (*setup_t)(void *, int, double, double, int, double);
typedef int (*set_real_t)(void *, const unsigned *, size_t, const double *);
typedef int (*set_integer_t)(void *, const unsigned *, size_t, const int *);
typedef int (*get_real_t)(void *, const unsigned *, size_t, double *);
typedef int (*do_step_t)(void *, double, double, int);
typedef void *(*floor_new_t)(int, double);
typedef int (*set_string_t)(void *, const unsigned *, size_t, const char *const *);

static void logger(void *env, const char *name, int status, const char *category, const char *message) {
    (void)env; (void)name; (void)category;
    if (status >= 3) fprintf(stderr, "FMU: %s\n", message);
}

typedef struct {
    const void *logger, *allocate, *free, *step_finished;
    void *environment;
} Callbacks;

static Callbacks callbacks = {(const void *)logger, NULL, NULL, NULL, NULL};

static void *load(const char *path) {
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) { fprintf(stderr, "cannot load %s: %s\n", path, dlerror()); exit(2); }
    return h;
}

static void *sym(void *h, const char *name) {
    void *p = dlsym(h, name);
    if (!p) { fprintf(stderr, "missing %s\n", name); exit(2); }
    return p;
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int compare(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n) {
    qsort(v, n, sizeof(double), compare);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Resident anonymous memory (heap and stacks), KiB: resident minus file-backed pages, so that
 * code pages faulted in late (a path first taken after the warm-up) do not count as growth. */
static long rss_kib(void) {
    FILE *f = fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0, shared = 0;
    if (f) { if (fscanf(f, "%ld %ld %ld", &pages, &resident, &shared) != 3) resident = shared = 0; fclose(f); }
    return (resident - shared) * 4;
}

struct api {
    instantiate_t instantiate; free_t free_instance; setup_t setup; component_t enter, exit_init;
    set_real_t set_real; set_integer_t set_integer; get_real_t get_real; do_step_t do_step;
};

static const unsigned VR_ZG = 30, VR_SPEED = 31, VR_ROAD_SOURCE = 20;
static const unsigned OUTPUTS[3] = {40, 41, 42};

/* An instance set up and not yet initialized, for the caller's parameters. */
static void *fresh(struct api *a, const char *guid) {
    void *c = a->instantiate("bench", 1, guid, NULL, &callbacks, 0, 0);
    if (!c) { fprintf(stderr, "instantiate failed\n"); exit(2); }
    a->setup(c, 0, 0.0, 0.0, 0, 0.0);
    return c;
}

static void *make(struct api *a, const char *guid, int road_source, double speed) {
    void *c = fresh(a, guid);
    a->set_integer(c, &VR_ROAD_SOURCE, 1, &road_source);
    a->set_real(c, &VR_SPEED, 1, &speed);
    a->enter(c);
    a->exit_init(c);
    return c;
}

/* Seconds for `steps` steps of h with the importer's pattern; the input is set to
 * `input + wobble * (k mod 8)` before step k. */
static double drive_varying(set_real_t set_real, do_step_t do_step, get_real_t get_real, void *c,
                            unsigned input_vr, double input, double wobble, long first,
                            long steps, double h, double *sink) {
    double out[3];
    double t0 = now();
    for (long k = first; k < first + steps; k++) {
        double value = input + wobble * (double)(k & 7);
        set_real(c, &input_vr, 1, &value);
        /* fmi2Warning (a first lift-off, a first stop) is a step done. */
        if (do_step(c, (double)k * h, h, 1) > 1) { fprintf(stderr, "step failed\n"); exit(2); }
        get_real(c, OUTPUTS, 3, out);
        *sink += out[0] + out[1] + out[2];
    }
    return now() - t0;
}

/* As drive_varying, from step `first`: zg varies from step to step; the speed is held (a new
 * speed costs new matrix exponentials, measured on its own below). */
static double drive_from(set_real_t set_real, do_step_t do_step, get_real_t get_real, void *c,
                         unsigned input_vr, double input, long first, long steps, double h,
                         double *sink) {
    double wobble = input_vr == VR_ZG ? 1e-6 : 0.0;
    return drive_varying(set_real, do_step, get_real, c, input_vr, input, wobble, first, steps, h, sink);
}

static double drive(set_real_t set_real, do_step_t do_step, get_real_t get_real, void *c,
                    unsigned input_vr, double input, long steps, double h, double *sink) {
    return drive_from(set_real, do_step, get_real, c, input_vr, input, 0, steps, h, sink);
}

int main(int argc, char **argv) {
    if (argc < 4) { fprintf(stderr, "usage: bench QuarterCar.so floor.so GUID [steps] [runs] [VehicleBody GUID]\n"); return 2; }
    void *lib = load(argv[1]), *floor_lib = load(argv[2]);
    const char *guid = argv[3];
    long steps = argc > 4 ? atol(argv[4]) : 1000000;
    int runs = argc > 5 ? atoi(argv[5]) : 5;
    struct api a = {
        sym(lib, "fmi2Instantiate"), sym(lib, "fmi2FreeInstance"), sym(lib, "fmi2SetupExperiment"),
        sym(lib, "fmi2EnterInitializationMode"), sym(lib, "fmi2ExitInitializationMode"),
        sym(lib, "fmi2SetReal"), sym(lib, "fmi2SetInteger"), sym(lib, "fmi2GetReal"), sym(lib, "fmi2DoStep"),
    };
    floor_new_t floor_new = sym(floor_lib, "floor_new");
    free_t floor_free = sym(floor_lib, "floor_free");
    set_real_t floor_set = sym(floor_lib, "fmi2SetReal");
    do_step_t floor_step = sym(floor_lib, "fmi2DoStep");
    get_real_t floor_get = sym(floor_lib, "fmi2GetReal");
    const double h = 1e-3;
    double sink = 0;
    struct { const char *name; int road_source; double speed; unsigned input; double value; int states; } cases[] = {
        {"external road, h = 1 ms", 1, 20.0, VR_ZG, 0.01, 15},
        {"generated road, 20 m/s (cells aligned)", 2, 20.0, VR_SPEED, 20.0, 17},
        {"generated road, 17 m/s (cells split)", 2, 17.0, VR_SPEED, 17.0, 17},
    };
    printf("%-42s %12s %12s %8s\n", "per step (median of runs)", "QuarterCar", "floor", "ratio");
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double ours[64], floors[64];
        for (int r = 0; r < runs; r++) {
            void *c = make(&a, guid, cases[i].road_source, cases[i].speed);
            ours[r] = drive(a.set_real, a.do_step, a.get_real, c, cases[i].input, cases[i].value, steps, h, &sink) / steps;
            a.free_instance(c);
            void *f = floor_new(cases[i].states, h);
            floors[r] = drive(floor_set, floor_step, floor_get, f, 0, cases[i].value, steps, h, &sink) / steps;
            floor_free(f);
        }
        double m = median(ours, runs), fm = median(floors, runs);
        printf("%-42s %9.1f ns %9.1f ns %7.2fx\n", cases[i].name, 1e9 * m, 1e9 * fm, m / fm);
    }
    /* A measured road (roadSource 4): the Belgian block of ASAM's samples, repeated, at 30 km/h,
     * a row every 1.2 ms, so nearly every 1 ms step is split at a row; beside the generated road
     * at 20 m/s in the same runs. */
    if (argc > 7) {
        set_string_t set_string = sym(lib, "fmi2SetString");
        const unsigned VR_FILE = 24, VR_V = 25, VR_BORDER = 26;
        const char *file = argv[7];
        const double v = 0.7, speed = 30.0 / 3.6;
        const int measured = 4, repeat = 3;
        long n = steps < 300000 ? steps : 300000;
        double on_track[64], generated[64];
        for (int r = 0; r < runs; r++) {
            void *c = fresh(&a, guid);
            a.set_integer(c, &VR_ROAD_SOURCE, 1, &measured);
            a.set_integer(c, &VR_BORDER, 1, &repeat);
            set_string(c, &VR_FILE, 1, &file);
            a.set_real(c, &VR_V, 1, &v);
            a.set_real(c, &VR_SPEED, 1, &speed);
            a.enter(c);
            if (a.exit_init(c) != 0) { fprintf(stderr, "the measured road %s was refused\n", file); exit(2); }
            on_track[r] = drive(a.set_real, a.do_step, a.get_real, c, VR_SPEED, speed, n, h, &sink) / n;
            a.free_instance(c);
            c = make(&a, guid, 2, 20.0);
            generated[r] = drive(a.set_real, a.do_step, a.get_real, c, VR_SPEED, 20.0, n, h, &sink) / n;
            a.free_instance(c);
        }
        double m = median(on_track, runs), g = median(generated, runs);
        printf("%-42s %9.1f ns  generated road 20 m/s %.1f ns, %.2fx\n", "measured road, Belgian block, 30 km/h", 1e9 * m, 1e9 * g, m / g);
    }
    /* An hour of driving at 1 ms on the generated road at 17 m/s. */
    {
        double times[64];
        for (int r = 0; r < runs; r++) {
            void *c = make(&a, guid, 2, 17.0);
            times[r] = drive(a.set_real, a.do_step, a.get_real, c, VR_SPEED, 17.0, 3600000, h, &sink);
            a.free_instance(c);
        }
        printf("%-42s %9.3f s  (target < 0.5 s)\n", "one hour of driving at 1 ms, 17 m/s", median(times, runs));
    }
    /* The asymmetric damper (c.compressionFactor 0.4, c.reboundFactor 2.5) on the generated
     * road at 20 m/s, class B and C (rougher roads lift the tire off: warnings), each change
     * of stroke located inside its step. */
    {
        const unsigned VR_FACTORS[2] = {6, 7}, VR_CLASS = 21;
        const double factors[2] = {0.4, 2.5};
        const int classes[2] = {2, 3};
        long n = steps < 200000 ? steps : 200000;
        for (int k = 0; k < 2; k++) {
            double linear[64], asymmetric[64];
            for (int r = 0; r < runs; r++) {
                for (int asym = 0; asym < 2; asym++) {
                    void *c = fresh(&a, guid);
                    a.set_integer(c, &VR_CLASS, 1, &classes[k]);
                    if (asym) a.set_real(c, VR_FACTORS, 2, factors);
                    a.enter(c);
                    a.exit_init(c);
                    double t = drive(a.set_real, a.do_step, a.get_real, c, VR_SPEED, 20.0, n, h, &sink) / n;
                    (asym ? asymmetric : linear)[r] = t;
                    a.free_instance(c);
                }
            }
            double l = median(linear, runs), m = median(asymmetric, runs);
            char name[64];
            snprintf(name, sizeof name, "asymmetric damper, class %c, 20 m/s", classes[k] == 2 ? 'B' : 'C');
            printf("%-42s %9.1f ns  vs %.1f ns linear: %.2fx (per 1 ms step; no target)\n", name, 1e9 * m, 1e9 * l, m / l);
        }
    }
    /* The unilateral tire (tire.contact = 1, the default) against the paper's linear tire
     * (tire.contact = 2) on the generated road at 20 m/s: class B (no lift-off: what watching
     * the contact costs) and class E (lift-offs located inside steps). */
    {
        const unsigned VR_CONTACT = 8, VR_CLASS = 21;
        const int classes[2] = {2, 5}, contacts[2] = {2, 1};
        long n = steps < 200000 ? steps : 200000;
        for (int k = 0; k < 2; k++) {
            double times[2][64];
            for (int r = 0; r < runs; r++) {
                for (int u = 0; u < 2; u++) {
                    void *c = fresh(&a, guid);
                    a.set_integer(c, &VR_CLASS, 1, &classes[k]);
                    a.set_integer(c, &VR_CONTACT, 1, &contacts[u]);
                    a.enter(c);
                    a.exit_init(c);
                    times[u][r] = drive(a.set_real, a.do_step, a.get_real, c, VR_SPEED, 20.0, n, h, &sink) / n;
                    a.free_instance(c);
                }
            }
            double l = median(times[0], runs), m = median(times[1], runs);
            char name[64];
            snprintf(name, sizeof name, "unilateral tire, class %c, 20 m/s", classes[k] == 2 ? 'B' : 'E');
            printf("%-42s %9.1f ns  vs %.1f ns linear tire: %.2fx (per 1 ms step; no target)\n", name, 1e9 * m, 1e9 * l, m / l);
        }
    }
    /* What watching the switches costs where none changes: the default corner (the unilateral
     * tire and both stops) against the paper's linear corner (tire.contact = 2, no stops, whose
     * step checks nothing), class B, on the external and the generated road; and the linear
     * corner against the floor with as many states, measured in the same runs. */
    {
        const unsigned VR_CONTACT = 8, VR_STOPS[2] = {56, 57};
        const int linear_contact = 2;
        const double no_stops[2] = {0.0, 0.0};
        struct { const char *name, *linear_name; int road_source; unsigned input; double value; int states; } roads[2] = {
            {"default corner, external road", "linear corner, external road", 1, VR_ZG, 0.01, 15},
            {"default corner, generated road 20 m/s", "linear corner, generated road 20 m/s", 2, VR_SPEED, 20.0, 17},
        };
        long n = steps < 500000 ? steps : 500000;
        for (int k = 0; k < 2; k++) {
            double times[2][64], floors[64];
            for (int r = 0; r < runs; r++) {
                void *f = floor_new(roads[k].states, h);
                floors[r] = drive(floor_set, floor_step, floor_get, f, 0, roads[k].value, n, h, &sink) / n;
                floor_free(f);
                for (int linear = 0; linear < 2; linear++) {
                    void *c = fresh(&a, guid);
                    a.set_integer(c, &VR_ROAD_SOURCE, 1, &roads[k].road_source);
                    if (linear) {
                        a.set_integer(c, &VR_CONTACT, 1, &linear_contact);
                        a.set_real(c, VR_STOPS, 2, no_stops);
                    }
                    a.enter(c);
                    a.exit_init(c);
                    times[linear][r] = drive(a.set_real, a.do_step, a.get_real, c, roads[k].input, roads[k].value, n, h, &sink) / n;
                    a.free_instance(c);
                }
            }
            double m = median(times[0], runs), l = median(times[1], runs), fm = median(floors, runs);
            printf("%-42s %9.1f ns  vs %.1f ns floor: %.2fx (target <= 1.10x)\n", roads[k].linear_name, 1e9 * l, 1e9 * fm, l / fm);
            printf("%-42s %9.1f ns  vs %.1f ns linear corner: %.2fx (per 1 ms step; no switch; target <= 1.15x)\n", roads[k].name, 1e9 * m, 1e9 * l, m / l);
        }
    }
    /* Steps that do not divide stats.interval (5 ms): samples fall inside steps. */
    {
        double times[64];
        const double steps_s[2] = {2e-3, 5e-3};
        for (int k = 0; k < 2; k++) {
            const long n = 200000;
            for (int r = 0; r < runs; r++) {
                void *c = make(&a, guid, 2, 17.0);
                drive(a.set_real, a.do_step, a.get_real, c, VR_SPEED, 17.0, 1000, steps_s[k], &sink);
                times[r] = drive_from(a.set_real, a.do_step, a.get_real, c, VR_SPEED, 17.0, 1000, n, steps_s[k], &sink) / n;
                a.free_instance(c);
            }
            char name[64];
            snprintf(name, sizeof name, "generated road, 17 m/s, h = %g ms", 1e3 * steps_s[k]);
            printf("%-42s %9.1f ns  (per step; no target)\n", name, 1e9 * median(times, runs));
        }
    }
    /* A master that changes the speed at every step (a drive cycle, a longitudinal model):
     * beside the same run at a constant speed, alternated in one process. Target: at most 3x
     * (issue "live speed"); each speed is held over its step and stepped exactly. The speeds
     * wander over 17 to 30 m/s, all different. */
    for (int pass = 0; pass < 2; pass++) {
        /* h = 1 ms, and 2 ms: a step that does not divide stats.interval, samples inside. */
        const double step_s = pass == 0 ? h : 2e-3;
        double live[64], held[64];
        const long n = 100000;
        for (int r = 0; r < runs; r++) {
            void *c = make(&a, guid, 2, 17.0);
            double out[3];
            double t0 = now();
            for (long k = 0; k < n; k++) {
                double speed = 17.0 + 1.3e-4 * (double)k;
                a.set_real(c, &(unsigned){VR_SPEED}, 1, &speed);
                if (a.do_step(c, (double)k * step_s, step_s, 1) != 0) { fprintf(stderr, "step failed\n"); exit(2); }
                a.get_real(c, OUTPUTS, 3, out);
                sink += out[0] + out[1] + out[2];
            }
            live[r] = (now() - t0) / n;
            a.free_instance(c);
            c = make(&a, guid, 2, 17.0);
            held[r] = drive(a.set_real, a.do_step, a.get_real, c, VR_SPEED, 17.0, n, step_s, &sink) / n;
            a.free_instance(c);
        }
        double l = median(live, runs), k = median(held, runs);
        char name[64];
        snprintf(name, sizeof name, "speed changed every step, h = %g ms", 1e3 * step_s);
        printf("%-42s %9.1f ns  vs %.1f ns at one speed: %.2fx (target <= 3x)\n", name, 1e9 * l, 1e9 * k, l / k);
    }
    /* Instantiate to initialized. */
    {
        double times[64];
        for (int r = 0; r < runs; r++) {
            const int n = 200;
            double t0 = now();
            for (int k = 0; k < n; k++) {
                void *c = make(&a, guid, 2, 20.0);
                a.free_instance(c);
            }
            times[r] = (now() - t0) / n;
        }
        printf("%-42s %9.1f us  (target < 1 ms)\n", "instantiate to initialized (generated road)", 1e6 * median(times, runs));
    }
    /* Memory over 10 million steps. */
    {
        void *c = make(&a, guid, 2, 17.0);
        drive(a.set_real, a.do_step, a.get_real, c, VR_SPEED, 17.0, 100000, h, &sink);
        long before = rss_kib();
        drive_from(a.set_real, a.do_step, a.get_real, c, VR_SPEED, 17.0, 100000, 10000000, h, &sink);
        long after = rss_kib();
        a.free_instance(c);
        printf("%-42s %+ld KiB over 10 million steps (anonymous RSS %ld -> %ld KiB)\n", "memory growth", after - before, before, after);
    }
    /* Steps as libcosim passes them: differences of nanosecond time points, which differ in
     * their last bits from step to step. */
    {
        double times[64];
        for (int r = 0; r < runs; r++) {
            void *c = make(&a, guid, 2, 17.0);
            const long n = steps / 4;
            const long ns = 4000000;
            double t0 = now();
            for (long k = 0; k < n; k++) {
                double from = (double)(k * ns) / 1e9, to = (double)((k + 1) * ns) / 1e9;
                if (a.do_step(c, from, to - from, 1) != 0) { fprintf(stderr, "step failed\n"); exit(2); }
            }
            times[r] = (now() - t0) / n;
            a.free_instance(c);
        }
        printf("%-42s %9.1f ns  (per step; no target)\n", "4 ms steps as libcosim passes them", 1e9 * median(times, runs));
    }
    /* VehicleBody, alone and carried by four QuarterCar corners (the 7-DOF vehicle), with the
     * exchange a master makes at each communication point. */
    if (argc > 6) {
        const char *body_guid = argv[6];
        const unsigned FORCES[4] = {20, 21, 22, 23}, VELOCITIES[4] = {30, 31, 32, 33};
        const unsigned VR_BODY_SOURCE = 23, VR_TOP_VELOCITY = 33, VR_STRUT_FORCE = 88;
        double body_times[64], vehicle_times[64];
        const long n = steps / 4;
        for (int r = 0; r < runs; r++) {
            void *body = a.instantiate("body", 1, body_guid, NULL, &callbacks, 0, 0);
            if (!body) { fprintf(stderr, "VehicleBody: instantiate failed\n"); exit(2); }
            a.setup(body, 0, 0.0, 0.0, 0, 0.0);
            a.enter(body);
            a.exit_init(body);
            double forces[4], velocities[4];
            double t0 = now();
            for (long k = 0; k < n; k++) {
                for (int i = 0; i < 4; i++) forces[i] = 100.0 * (double)((k + i) & 7) - 350.0;
                a.set_real(body, FORCES, 4, forces);
                if (a.do_step(body, (double)k * h, h, 1) != 0) { fprintf(stderr, "step failed\n"); exit(2); }
                a.get_real(body, VELOCITIES, 4, velocities);
                sink += velocities[0];
            }
            body_times[r] = (now() - t0) / n;
            a.free_instance(body);

            body = a.instantiate("body", 1, body_guid, NULL, &callbacks, 0, 0);
            a.setup(body, 0, 0.0, 0.0, 0, 0.0);
            a.enter(body);
            a.exit_init(body);
            void *corners[4];
            for (int i = 0; i < 4; i++) {
                corners[i] = a.instantiate("corner", 1, guid, NULL, &callbacks, 0, 0);
                int source = 2, seed = 1 + (i & 1);
                const unsigned VR_SEED = 22;
                a.setup(corners[i], 0, 0.0, 0.0, 0, 0.0);
                a.set_integer(corners[i], &VR_BODY_SOURCE, 1, &source);
                a.set_integer(corners[i], &VR_SEED, 1, &seed);
                a.enter(corners[i]);
                a.exit_init(corners[i]);
            }
            t0 = now();
            for (long k = 0; k < n; k++) {
                a.get_real(body, VELOCITIES, 4, velocities);
                for (int i = 0; i < 4; i++) {
                    a.set_real(corners[i], &VR_TOP_VELOCITY, 1, &velocities[i]);
                    a.get_real(corners[i], &VR_STRUT_FORCE, 1, &forces[i]);
                }
                a.set_real(body, FORCES, 4, forces);
                if (a.do_step(body, (double)k * h, h, 1) != 0) { fprintf(stderr, "step failed\n"); exit(2); }
                for (int i = 0; i < 4; i++)
                    if (a.do_step(corners[i], (double)k * h, h, 1) != 0) { fprintf(stderr, "step failed\n"); exit(2); }
            }
            vehicle_times[r] = (now() - t0) / n;
            a.get_real(body, VELOCITIES, 4, velocities);
            sink += velocities[0];
            a.free_instance(body);
            for (int i = 0; i < 4; i++) a.free_instance(corners[i]);
        }
        printf("%-42s %9.1f ns  (per step; no target)\n", "VehicleBody, 4 forces in, 4 velocities out", 1e9 * median(body_times, runs));
        printf("%-42s %9.1f ns  (per step; no target)\n", "7-DOF vehicle: body + 4 corners, 1 ms", 1e9 * median(vehicle_times, runs));
    }
    fprintf(stderr, "(checksum %g)\n", sink);
    return 0;
}
