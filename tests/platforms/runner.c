/* The platforms test's importer: loads one platform's FMU binary and makes the fmi2 calls that
 * a script on standard input names, one a line, printing one line for each call: its status
 * and every value it returns as the 16 hex digits of its 64 bits (reals are given the same
 * way), so that the transcripts of two platforms compare bit for bit. The same source builds
 * for Linux (gcc, dlopen) and for Windows (mingw, LoadLibrary; run under wine here).
 *
 * Usage: runner LIBRARY < script
 *
 * Script lines (ID: an instance slot 0..7; VR: a value reference; X: a real as 16 hex digits
 * of its bits):
 *   instantiate ID NAME GUID           fmi2Instantiate (Co-Simulation, logging on)
 *   setup ID START STOP                fmi2SetupExperiment (X X), stop time defined
 *   enter ID | exit ID | terminate ID | reset ID | free ID
 *   setr ID VR X [VR X ...]            fmi2SetReal
 *   seti ID VR N [VR N ...]            fmi2SetInteger
 *   getr ID VR [VR ...]                fmi2GetReal
 *   geti ID VR [VR ...]                fmi2GetInteger
 *   inder ID ORDER VR X [VR X ...]     fmi2SetRealInputDerivatives
 *   outder ID ORDER VR [VR ...]        fmi2GetRealOutputDerivatives
 *   step ID T H                        fmi2DoStep (X X), no set prior state
 *   save ID PATH                       fmi2GetFMUstate + fmi2SerializeFMUstate, written to PATH
 *   load ID PATH                       fmi2DeSerializeFMUstate of PATH + fmi2SetFMUstate
 * The logger prints "log STATUS CATEGORY MESSAGE". */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <fcntl.h>
#include <io.h>
#include <windows.h>
#else
#include <dlfcn.h>
#endif

typedef void *Component;
typedef void *State;
typedef int (*component_fn)(Component);
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void *step_finished;
    void *environment;
} Callbacks;

static struct {
    Component (*instantiate)(const char *, int, const char *, const char *, const Callbacks *, int, int);
    void (*free_instance)(Component);
    int (*setup)(Component, int, double, double, int, double);
    component_fn enter, exit, terminate, reset;
    int (*set_real)(Component, const unsigned *, size_t, const double *);
    int (*set_integer)(Component, const unsigned *, size_t, const int *);
    int (*get_real)(Component, const unsigned *, size_t, double *);
    int (*get_integer)(Component, const unsigned *, size_t, int *);
    int (*input_derivatives)(Component, const unsigned *, size_t, const int *, const double *);
    int (*output_derivatives)(Component, const unsigned *, size_t, const int *, double *);
    int (*do_step)(Component, double, double, int);
    int (*get_state)(Component, State *);
    int (*set_state)(Component, State);
    int (*free_state)(Component, State *);
    int (*serialized_size)(Component, State, size_t *);
    int (*serialize)(Component, State, char *, size_t);
    int (*deserialize)(Component, const char *, size_t, State *);
} fmi;

/* The FMU formats its own messages; the logger prints them as given (no % in them is
 * expanded, as the FMU passes none). */
static void logger(void *env, const char *name, int status, const char *category, const char *message, ...) {
    (void)env;
    (void)name;
    printf("log %d %s %s\n", status, category, message);
}

static void fail(const char *what, const char *detail) {
    fprintf(stderr, "runner: %s %s\n", what, detail);
    exit(2);
}

#ifdef _WIN32
static HMODULE library;
static void *symbol(const char *name) {
    void *p = (void *)GetProcAddress(library, name);
    if (!p) fail("missing export", name);
    return p;
}
static void open_library(const char *path) {
    library = LoadLibraryA(path);
    if (!library) {
        char code[32];
        snprintf(code, sizeof code, "(error %lu)", (unsigned long)GetLastError());
        fail("cannot load", code);
    }
}
#else
static void *library;
static void *symbol(const char *name) {
    void *p = dlsym(library, name);
    if (!p) fail("missing export", name);
    return p;
}
static void open_library(const char *path) {
    library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!library) fail("cannot load", dlerror());
}
#endif

#define BIND(field, name) *(void **)(&fmi.field) = symbol(name)

static void bind_all(void) {
    BIND(instantiate, "fmi2Instantiate");
    BIND(free_instance, "fmi2FreeInstance");
    BIND(setup, "fmi2SetupExperiment");
    BIND(enter, "fmi2EnterInitializationMode");
    BIND(exit, "fmi2ExitInitializationMode");
    BIND(terminate, "fmi2Terminate");
    BIND(reset, "fmi2Reset");
    BIND(set_real, "fmi2SetReal");
    BIND(set_integer, "fmi2SetInteger");
    BIND(get_real, "fmi2GetReal");
    BIND(get_integer, "fmi2GetInteger");
    BIND(input_derivatives, "fmi2SetRealInputDerivatives");
    BIND(output_derivatives, "fmi2GetRealOutputDerivatives");
    BIND(do_step, "fmi2DoStep");
    BIND(get_state, "fmi2GetFMUstate");
    BIND(set_state, "fmi2SetFMUstate");
    BIND(free_state, "fmi2FreeFMUstate");
    BIND(serialized_size, "fmi2SerializedFMUstateSize");
    BIND(serialize, "fmi2SerializeFMUstate");
    BIND(deserialize, "fmi2DeSerializeFMUstate");
}

#define MAX_VALUES 64
#define SLOTS 8
static Component slots[SLOTS];

static double real_of(const char *token) {
    uint64_t bits = strtoull(token, NULL, 16);
    double x;
    memcpy(&x, &bits, sizeof x);
    return x;
}

static void print_real(double x) {
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    printf(" %016llx", (unsigned long long)bits);
}

static char *next(void) {
    return strtok(NULL, " \t\r\n");
}

static char *required(const char *command) {
    char *token = next();
    if (!token) fail("missing argument to", command);
    return token;
}

static Component slot(const char *command) {
    int id = atoi(required(command));
    if (id < 0 || id >= SLOTS) fail("no such slot in", command);
    return slots[id];
}

/* Reads the rest of the line as value references (and, with values, a value after each). */
static size_t references(unsigned *vrs, char **values, const char *command) {
    size_t n = 0;
    char *token;
    while ((token = next()) != NULL) {
        if (n == MAX_VALUES) fail("too many values in", command);
        vrs[n] = (unsigned)strtoul(token, NULL, 10);
        if (values) values[n] = required(command);
        n++;
    }
    return n;
}

static void run_line(char *line) {
    unsigned vrs[MAX_VALUES];
    char *values[MAX_VALUES];
    double reals[MAX_VALUES];
    int integers[MAX_VALUES];
    static const Callbacks callbacks = {logger, calloc, free, NULL, NULL};
    char *command = strtok(line, " \t\r\n");
    if (!command || command[0] == '#') return;
    if (!strcmp(command, "instantiate")) {
        int id = atoi(required(command));
        const char *name = required(command);
        const char *guid = required(command);
        if (id < 0 || id >= SLOTS) fail("no such slot in", command);
        slots[id] = fmi.instantiate(name, 1, guid, "", &callbacks, 0, 1);
        printf("instantiate %s\n", slots[id] ? "ok" : "null");
    } else if (!strcmp(command, "setup")) {
        Component c = slot(command);
        double start = real_of(required(command)), stop = real_of(required(command));
        printf("setup %d\n", fmi.setup(c, 0, 0.0, start, 1, stop));
    } else if (!strcmp(command, "enter")) {
        printf("enter %d\n", fmi.enter(slot(command)));
    } else if (!strcmp(command, "exit")) {
        printf("exit %d\n", fmi.exit(slot(command)));
    } else if (!strcmp(command, "terminate")) {
        printf("terminate %d\n", fmi.terminate(slot(command)));
    } else if (!strcmp(command, "reset")) {
        printf("reset %d\n", fmi.reset(slot(command)));
    } else if (!strcmp(command, "free")) {
        int id = atoi(required(command));
        if (id < 0 || id >= SLOTS) fail("no such slot in", command);
        fmi.free_instance(slots[id]);
        slots[id] = NULL;
        printf("free\n");
    } else if (!strcmp(command, "setr") || !strcmp(command, "seti")) {
        Component c = slot(command);
        size_t n = references(vrs, values, command);
        int status;
        if (command[3] == 'r') {
            for (size_t i = 0; i < n; i++) reals[i] = real_of(values[i]);
            status = fmi.set_real(c, vrs, n, reals);
        } else {
            for (size_t i = 0; i < n; i++) integers[i] = atoi(values[i]);
            status = fmi.set_integer(c, vrs, n, integers);
        }
        printf("%s %d\n", command, status);
    } else if (!strcmp(command, "getr") || !strcmp(command, "geti")) {
        Component c = slot(command);
        size_t n = references(vrs, NULL, command);
        if (command[3] == 'r') {
            int status = fmi.get_real(c, vrs, n, reals);
            printf("getr %d", status);
            for (size_t i = 0; status <= 1 && i < n; i++) print_real(reals[i]);
        } else {
            int status = fmi.get_integer(c, vrs, n, integers);
            printf("geti %d", status);
            for (size_t i = 0; status <= 1 && i < n; i++) printf(" %d", integers[i]);
        }
        printf("\n");
    } else if (!strcmp(command, "inder") || !strcmp(command, "outder")) {
        Component c = slot(command);
        int order = atoi(required(command));
        int orders[MAX_VALUES];
        size_t n = references(vrs, command[0] == 'i' ? values : NULL, command);
        for (size_t i = 0; i < n; i++) orders[i] = order;
        if (command[0] == 'i') {
            for (size_t i = 0; i < n; i++) reals[i] = real_of(values[i]);
            printf("inder %d\n", fmi.input_derivatives(c, vrs, n, orders, reals));
        } else {
            int status = fmi.output_derivatives(c, vrs, n, orders, reals);
            printf("outder %d", status);
            for (size_t i = 0; status <= 1 && i < n; i++) print_real(reals[i]);
            printf("\n");
        }
    } else if (!strcmp(command, "step")) {
        Component c = slot(command);
        double t = real_of(required(command)), h = real_of(required(command));
        printf("step %d\n", fmi.do_step(c, t, h, 1));
    } else if (!strcmp(command, "save")) {
        Component c = slot(command);
        const char *path = required(command);
        State state = NULL;
        size_t size = 0;
        int status = fmi.get_state(c, &state);
        if (status <= 1) status = fmi.serialized_size(c, state, &size);
        char *bytes = status <= 1 ? malloc(size ? size : 1) : NULL;
        if (bytes) status = fmi.serialize(c, state, bytes, size);
        if (status <= 1) {
            FILE *f = fopen(path, "wb");
            if (!f || fwrite(bytes, 1, size, f) != size) fail("cannot write", path);
            fclose(f);
        }
        if (state) fmi.free_state(c, &state);
        free(bytes);
        printf("save %d %zu\n", status, size);
    } else if (!strcmp(command, "load")) {
        Component c = slot(command);
        const char *path = required(command);
        FILE *f = fopen(path, "rb");
        if (!f) fail("cannot read", path);
        static char bytes[1 << 20];
        size_t size = fread(bytes, 1, sizeof bytes, f);
        fclose(f);
        State state = NULL;
        int status = fmi.deserialize(c, bytes, size, &state);
        if (status <= 1) status = fmi.set_state(c, state);
        if (state) fmi.free_state(c, &state);
        printf("load %d %zu\n", status, size);
    } else {
        fail("unknown command", command);
    }
}

int main(int argc, char **argv) {
    static char line[1 << 16];
    if (argc != 2) fail("usage:", "runner LIBRARY < script");
#ifdef _WIN32
    /* Lines end in \n on both platforms, so that the transcripts compare byte for byte. */
    _setmode(_fileno(stdout), _O_BINARY);
#endif
    open_library(argv[1]);
    bind_all();
    while (fgets(line, sizeof line, stdin)) {
        run_line(line);
    }
    fflush(stdout);
    return 0;
}
