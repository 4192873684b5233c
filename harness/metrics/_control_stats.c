/*
 * One control tick of the flight-control statistics, compiled: harness.pilots.energy_report
 * .control_sample followed by harness.metrics.control.ControlMonitor.update_reference,
 * operation for operation (held to them bit for bit by tests/metrics/test_control_stats.py).
 *
 * tick(stats, *inputs) -> the tick's true roll rate [rad/s]. ``stats`` is an array('d') of
 * 2 + 5 × 15 doubles, updated in place: the ticks, the saturated ticks, then for each of
 * ControlMonitor._NAMES its count, minimum, maximum, largest |x| and sum of squares (NaN
 * samples skipped, as _Stat.add does). The inputs are INPUT_NAMES.
 */
#include "../_compiled.h"

#define INPUTS(X)                                                                          \
    X(P) X(Q) X(R) X(ROLL) X(PITCH) X(HEADING) X(AIRSPEED) X(ALTITUDE) X(T)                \
    X(PITCH_REF) X(ROLL_REF) X(HEADING_REF) X(ALTITUDE_REF) X(HEADING_TARGET)              \
    X(HEADING_LAST_START) X(SETTLED_RAD) X(DEMAND_ELEVATOR) X(DEMAND_AILERON)              \
    X(DEMAND_RUDDER) X(DEMAND_THROTTLE) X(SATURATED) X(THROTTLE_IS_ANGLE)                 \
    X(THROTTLE_NORM) X(DEG)

/* ControlMonitor._NAMES, in its order */
enum {
    ST_ELEVATOR, ST_THROTTLE, ST_THROTTLE_NORM, ST_AILERON, ST_RUDDER, ST_PITCH,
    ST_PITCH_RATE, ST_AIRSPEED, ST_ROLL, ST_ROLL_RATE, ST_E_PITCH, ST_E_ALT, ST_E_HEADING,
    ST_E_ROLL, ST_SETTLED, N_STATS
};
static const char *stat_names[] = {
    "elevator", "throttle", "throttle_norm", "aileron", "rudder", "pitch", "pitch_rate",
    "airspeed", "roll", "roll_rate", "e_pitch", "e_alt", "e_heading", "e_roll", "settled"};
#define N_DOUBLES (2 + 5 * N_STATS)

#define ENUM_I(n) IN_##n,
enum { INPUTS(ENUM_I) N_INPUTS };
#define NAME(n) #n,
static const char *input_names[] = {INPUTS(NAME)};

/* _Stat.add */
static inline void add(double *stats, int k, double x) {
    if (x != x) return;
    double *s = stats + 2 + 5 * k;
    s[0] += 1.0;
    if (x < s[1]) s[1] = x;
    if (x > s[2]) s[2] = x;
    double a = x < 0.0 ? -x : x;
    if (a > s[3]) s[3] = a;
    s[4] += x * x;
}

static PyObject *tick(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 1 + N_INPUTS) {
        PyErr_Format(PyExc_TypeError, "tick() takes %d arguments (%zd given)", 1 + N_INPUTS,
                     nargs);
        return NULL;
    }
    double in[N_INPUTS];
    if (arg_doubles(args + 1, N_INPUTS, in) < 0) return NULL;
    Py_buffer view;
    if (double_buffer(args[0], &view, N_DOUBLES, 1, "stats") < 0) return NULL;
    double *st = view.buf;
    const double deg = in[IN_DEG];

    /* control_sample */
    double p = in[IN_P], q = in[IN_Q], r = in[IN_R];
    double roll = in[IN_ROLL], pitch = in[IN_PITCH];
    double sp = sin(roll), cp = cos(roll), tp = tan(pitch);
    int domain = (isnan(sp) || isnan(cp)) && !isnan(roll);
    domain = domain || (isnan(tp) && !isnan(pitch));
    if (domain) {
        PyBuffer_Release(&view);
        PyErr_SetString(PyExc_ValueError, "math domain error");
        return NULL;
    }
    double pitch_rate = q * cp - r * sp;
    double roll_rate = p + (q * sp + r * cp) * tp;
    int settled = in[IN_T] >= in[IN_HEADING_LAST_START]
                  && fabs(in[IN_HEADING_REF] - in[IN_HEADING_TARGET]) < in[IN_SETTLED_RAD];
    double throttle_rad = in[IN_THROTTLE_IS_ANGLE] != 0.0 ? in[IN_DEMAND_THROTTLE] : NAN;
    /* demand != surfaces, as Python compares the two (given: its tuple equality takes the
       very same NaN object for equal) */
    int saturated = in[IN_SATURATED] != 0.0;

    /* ControlMonitor.update */
    st[0] += 1.0;
    if (saturated) st[1] += 1.0;
    add(st, ST_ELEVATOR, in[IN_DEMAND_ELEVATOR] * deg);
    add(st, ST_THROTTLE, throttle_rad * deg);
    add(st, ST_THROTTLE_NORM, in[IN_THROTTLE_NORM]);
    add(st, ST_AILERON, in[IN_DEMAND_AILERON] * deg);
    add(st, ST_RUDDER, in[IN_DEMAND_RUDDER] * deg);
    add(st, ST_PITCH, pitch * deg);
    add(st, ST_PITCH_RATE, pitch_rate * deg);
    add(st, ST_AIRSPEED, in[IN_AIRSPEED]);
    add(st, ST_ROLL, roll * deg);
    add(st, ST_ROLL_RATE, roll_rate * deg);
    add(st, ST_E_PITCH, (pitch - in[IN_PITCH_REF]) * deg);
    add(st, ST_E_ALT, in[IN_ALTITUDE] - in[IN_ALTITUDE_REF]);
    add(st, ST_E_HEADING, wrap_pi(in[IN_HEADING] - in[IN_HEADING_REF]) * deg);
    add(st, ST_E_ROLL, (roll - in[IN_ROLL_REF]) * deg);
    if (settled) add(st, ST_SETTLED, wrap_pi(in[IN_HEADING] - in[IN_HEADING_TARGET]) * deg);
    PyBuffer_Release(&view);
    return PyFloat_FromDouble(roll_rate);
}

static PyMethodDef methods[] = {
    {"tick", (PyCFunction)(void (*)(void))tick, METH_FASTCALL,
     "tick(stats, *inputs) -> roll rate: one control tick of the statistics."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_control_stats",
                                    "The flight-control statistics' tick, compiled.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__control_stats(void) {
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    const char *keys[] = {"STAT_NAMES", "INPUT_NAMES"};
    PyObject *values[] = {name_tuple(stat_names, N_STATS), name_tuple(input_names, N_INPUTS)};
    if (add_constants(m, 2, keys, values) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
