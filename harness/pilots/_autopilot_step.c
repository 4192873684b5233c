/*
 * The cascaded autopilot's control law, compiled: harness.pilots.autopilot.Autopilot
 * .update_reference after its references have advanced, operation for operation (held to it
 * bit for bit by tests/pilots/test_autopilot_step.py).
 *
 * law(params, integrals, *inputs) -> (aileron, elevator, rudder, throttle), JSBSim's
 * normalised commands before their clip. ``params`` is an array('d') of PARAM_NAMES (the
 * gains, the integrators' limits, the trim); ``integrals`` an array('d') of the five
 * integrators (heading, bank, altitude, pitch, speed), updated in place; the inputs are
 * INPUT_NAMES (the references now, the state, the tick).
 */
#include "../_compiled.h"

#define PARAMS(X)                                                                          \
    X(G_MPS2) X(QBAR_TRIM) X(TRIM_THROTTLE) X(HEADING_RATE_GAIN) X(HEADING_INTEGRAL)       \
    X(BANK_MAX) X(BANK_GAIN) X(ROLL_RATE_GAIN) X(BANK_INTEGRAL) X(SIDESLIP_GAIN)           \
    X(YAW_RATE_GAIN) X(ALTITUDE_GAIN) X(ALTITUDE_INTEGRAL) X(GAMMA_MAX) X(PITCH_GAIN)      \
    X(PITCH_RATE_GAIN) X(PITCH_INTEGRAL) X(SPEED_GAIN) X(SPEED_INTEGRAL) X(LIMIT_HEADING)  \
    X(LIMIT_BANK) X(LIMIT_ALT) X(LIMIT_PITCH) X(LIMIT_SPEED)

#define INPUTS(X)                                                                          \
    X(HEADING_REF) X(HEADING_REF_RATE) X(ALTITUDE_REF) X(ALTITUDE_REF_RATE)                \
    X(AIRSPEED_REF) X(HEADING) X(ROLL) X(PITCH) X(P) X(Q) X(R) X(BETA) X(ALTITUDE)         \
    X(VERTICAL_SPEED) X(AIRSPEED) X(DT)

enum { I_HEADING, I_BANK, I_ALT, I_PITCH, I_SPEED, N_INTEGRALS };
#define ENUM_P(n) P_##n,
#define ENUM_I(n) IN_##n,
enum { PARAMS(ENUM_P) N_PARAMS };
enum { INPUTS(ENUM_I) N_INPUTS };
#define NAME(n) #n,
static const char *param_names[] = {PARAMS(NAME)};
static const char *input_names[] = {INPUTS(NAME)};
static const char *integral_names[] = {"HEADING", "BANK", "ALTITUDE", "PITCH", "SPEED"};

/* autopilot._clip: max(-limit, min(limit, x)) in its comparisons (NaN gives the limit) */
static inline double clip(double x, double limit) {
    x = x < limit ? x : limit;
    return x > -limit ? x : -limit;
}

static int domain_error;
static inline double checked(double x, double r) {
    if (isnan(r) && !isnan(x)) domain_error = 1;
    return r;
}

/* _Integrator.add */
static inline double add(double *integrals, int k, double limit, double x) {
    integrals[k] = clip(integrals[k] + x, limit);
    return integrals[k];
}

static PyObject *law(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 2 + N_INPUTS) {
        PyErr_Format(PyExc_TypeError, "law() takes %d arguments (%zd given)", 2 + N_INPUTS,
                     nargs);
        return NULL;
    }
    double in[N_INPUTS];
    if (arg_doubles(args + 2, N_INPUTS, in) < 0) return NULL;
    Py_buffer pv, iv;
    if (double_buffer(args[0], &pv, N_PARAMS, 0, "params") < 0) return NULL;
    if (double_buffer(args[1], &iv, N_INTEGRALS, 1, "integrals") < 0) {
        PyBuffer_Release(&pv);
        return NULL;
    }
    const double *p = pv.buf;
    double *ig = iv.buf;
    const double G = p[P_G_MPS2], dt = in[IN_DT];
    domain_error = 0;

    /* v = max(V, 1) */
    double v = in[IN_AIRSPEED] < 1.0 ? 1.0 : in[IN_AIRSPEED];
    double qbar = 0.5 * v * v;
    double qbar_scale = p[P_QBAR_TRIM] / (qbar > 1.0 ? qbar : 1.0);

    /* Lateral */
    double heading_err = wrap_pi(in[IN_HEADING_REF] - in[IN_HEADING]);
    double i_heading = add(ig, I_HEADING, p[P_LIMIT_HEADING], p[P_HEADING_INTEGRAL] * heading_err * dt);
    double turn_rate = in[IN_HEADING_REF_RATE] + p[P_HEADING_RATE_GAIN] * heading_err + i_heading;
    double bank_cmd = atan(v * turn_rate / G);
    bank_cmd = clip(bank_cmd, p[P_BANK_MAX]);
    double roll = in[IN_ROLL], pitch = in[IN_PITCH];
    double bank_err = bank_cmd - roll;
    double i_bank = add(ig, I_BANK, p[P_LIMIT_BANK], p[P_BANK_INTEGRAL] * bank_err * dt);
    double aileron = qbar_scale * (p[P_BANK_GAIN] * bank_err - p[P_ROLL_RATE_GAIN] * in[IN_P]);
    aileron = aileron + i_bank;
    double r_turn = (G / v) * checked(roll, sin(roll)) * checked(pitch, cos(pitch));
    double rudder = qbar_scale * (p[P_YAW_RATE_GAIN] * (in[IN_R] - r_turn)
                                  - p[P_SIDESLIP_GAIN] * in[IN_BETA]);

    /* Longitudinal */
    double alt_err = in[IN_ALTITUDE_REF] - in[IN_ALTITUDE];
    double i_alt = add(ig, I_ALT, p[P_LIMIT_ALT], p[P_ALTITUDE_INTEGRAL] * alt_err * dt);
    double vz_cmd = in[IN_ALTITUDE_REF_RATE] + p[P_ALTITUDE_GAIN] * alt_err + i_alt;
    double gamma_cmd = clip(asin(clip(vz_cmd / v, 1.0)), p[P_GAMMA_MAX]);
    double gamma = asin(clip(in[IN_VERTICAL_SPEED] / v, 1.0));
    double gamma_err = gamma_cmd - gamma;
    double i_pitch = add(ig, I_PITCH, p[P_LIMIT_PITCH], p[P_PITCH_INTEGRAL] * gamma_err * dt);
    double q_turn = (G / v) * checked(roll, sin(roll)) * checked(roll, tan(roll));
    double elevator = -qbar_scale * (p[P_PITCH_GAIN] * gamma_err
                                     - p[P_PITCH_RATE_GAIN] * (in[IN_Q] - q_turn))
                      - i_pitch;

    /* Speed */
    double speed_err = in[IN_AIRSPEED_REF] - in[IN_AIRSPEED];
    double base = p[P_TRIM_THROTTLE] + p[P_SPEED_GAIN] * speed_err;
    int pushing_limit = (base + ig[I_SPEED] >= 1.0 && speed_err > 0.0)
                        || (base + ig[I_SPEED] <= 0.0 && speed_err < 0.0);
    if (!pushing_limit) add(ig, I_SPEED, p[P_LIMIT_SPEED], p[P_SPEED_INTEGRAL] * speed_err * dt);
    double throttle = base + ig[I_SPEED];
    PyBuffer_Release(&pv);
    PyBuffer_Release(&iv);
    if (domain_error) {
        PyErr_SetString(PyExc_ValueError, "math domain error");
        return NULL;
    }
    return Py_BuildValue("(dddd)", aileron, elevator, rudder, throttle);
}

static PyMethodDef methods[] = {
    {"law", (PyCFunction)(void (*)(void))law, METH_FASTCALL,
     "law(params, integrals, *inputs) -> (aileron, elevator, rudder, throttle)."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_autopilot_step",
                                    "The autopilot's control law, compiled.", -1, methods};

PyMODINIT_FUNC PyInit__autopilot_step(void) {
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    const char *keys[] = {"PARAM_NAMES", "INPUT_NAMES", "INTEGRAL_NAMES"};
    PyObject *values[] = {name_tuple(param_names, N_PARAMS), name_tuple(input_names, N_INPUTS),
                          name_tuple(integral_names, N_INTEGRALS)};
    if (add_constants(m, 3, keys, values) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
