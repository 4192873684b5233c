/*
 * The per-tick state read, compiled: harness.world.aircraft.Aircraft.state_reference's
 * property reads and unit conversions and harness.world.frames.EnuFrame.position_and_vectors,
 * operation for operation (held to them bit for bit by tests/world/test_state_read.py).
 *
 * state(getters, throttle_getters, frame, layout) calls each JSBSim property node's bound
 * get_double_value in the order of aircraft._STATE_PROPS, converts as the Python does, and
 * returns the AircraftState itself, as Aircraft.state_reference builds it: positions,
 * velocities and wind in the scenario's ENU frame, the heading wrapped to [0, 2π).
 * ``frame`` is an array('d') of FRAME_NAMES: the frame's ECEF origin, its rotation's rows,
 * WGS-84's a and e², and the feet-to-metres and slug/ft³-to-kg/m³ factors. ``layout`` is
 * (the AircraftState class, the Controls class, the member descriptors of STATE_FIELDS and
 * of CONTROLS_FIELDS in those orders, a float64 array of shape (3,) whose copies become the
 * state's vectors). The instance is made as the frozen dataclass's own __init__ makes it
 * (its slots set through their descriptors; neither class has a __post_init__), with no
 * Python frame in between.
 */
#include "../_compiled.h"

enum {
    F_OX, F_OY, F_OZ, F_A, F_B, F_C, F_D, F_E, F_F, F_G, F_H, F_I, F_WGS84_A, F_WGS84_E2,
    F_FT_TO_M, F_SLUG_FT3_TO_KG_M3, N_FRAME
};
static const char *frame_names[] = {
    "OX", "OY", "OZ", "A", "B", "C", "D", "E", "F", "G", "H", "I", "WGS84_A", "WGS84_E2",
    "FT_TO_M", "SLUG_FT3_TO_KG_M3"};
#define N_PROPS 24

/* math.sin/cos/sqrt: ValueError where a non-NaN argument gives NaN. */
static int domain_error = 0;
static inline double checked(double x, double r) {
    if (isnan(r) && !isnan(x)) domain_error = 1;
    return r;
}

static int call_doubles(PyObject *getters, double *out, Py_ssize_t n) {
    for (Py_ssize_t i = 0; i < n; i++) {
        PyObject *x = PyObject_CallNoArgs(PyList_GET_ITEM(getters, i));
        if (x == NULL) return -1;
        out[i] = PyFloat_AsDouble(x);
        Py_DECREF(x);
        if (out[i] == -1.0 && PyErr_Occurred()) return -1;
    }
    return 0;
}


/* What one read gives: the floats, then pos, vel and wind. */
enum {
    V_T, V_LAT, V_LON, V_ALT, V_PHI, V_THETA, V_HEADING, V_P, V_Q, V_R, V_VT, V_ALPHA,
    V_BETA, V_AIL, V_ELEV, V_RUD, V_RHO, V_CLIMB, N_VALUES
};

typedef struct {
    double v[N_VALUES];
    double vec[3][3]; /* pos, vel, wind (ENU) */
    PyObject *throttles; /* a new tuple */
} Reading;

static int compute(PyObject *const *args, Py_ssize_t nargs, Reading *out) {
    if (nargs < 3 || !PyList_CheckExact(args[0]) || !PyList_CheckExact(args[1])) {
        PyErr_SetString(PyExc_TypeError, "state(getters: list, throttle_getters: list, frame, layout)");
        return -1;
    }
    if (PyList_GET_SIZE(args[0]) != N_PROPS) {
        PyErr_Format(PyExc_ValueError, "state(): expected %d getters", N_PROPS);
        return -1;
    }
    Py_buffer view;
    if (double_buffer(args[2], &view, N_FRAME, 0, "frame") < 0) return -1;
    double fr[N_FRAME];
    memcpy(fr, view.buf, sizeof fr);
    PyBuffer_Release(&view);

    double v[N_PROPS];
    if (call_doubles(args[0], v, N_PROPS) < 0) return -1;
    Py_ssize_t n_thr = PyList_GET_SIZE(args[1]);
    PyObject *throttles = PyTuple_New(n_thr);
    if (throttles == NULL) return -1;
    for (Py_ssize_t i = 0; i < n_thr; i++) {
        PyObject *x = PyObject_CallNoArgs(PyList_GET_ITEM(args[1], i));
        if (x == NULL) {
            Py_DECREF(throttles);
            return -1;
        }
        PyTuple_SET_ITEM(throttles, i, x);
    }
    double t = v[0], lat_deg = v[1], lon_deg = v[2], h_ft = v[3];
    double vn = v[4], ve = v[5], vd = v[6], phi = v[7], theta = v[8], psi = v[9];
    double p = v[10], q = v[11], r = v[12], vt = v[13], alpha = v[14], beta = v[15];
    double ail = v[16], elev = v[17], rud = v[18], rho = v[19];
    double wn = v[20], we = v[21], wd = v[22];
    const double ft = fr[F_FT_TO_M];
    double alt = h_ft * ft;
    double vecs[2][3] = {{ve * ft, vn * ft, -vd * ft}, {we * ft, wn * ft, -wd * ft}};

    /* EnuFrame.position_and_vectors */
    domain_error = 0;
    double lat = lat_deg * (M_PI / 180.0), lon = lon_deg * (M_PI / 180.0);
    double slat = checked(lat, sin(lat)), clat = checked(lat, cos(lat));
    double slon = checked(lon, sin(lon)), clon = checked(lon, cos(lon));
    double under = 1.0 - fr[F_WGS84_E2] * slat * slat;
    double root = checked(under, sqrt(under));
    if (domain_error) {
        Py_DECREF(throttles);
        PyErr_SetString(PyExc_ValueError, "math domain error");
        return -1;
    }
    if (root == 0.0) {
        Py_DECREF(throttles);
        PyErr_SetString(PyExc_ZeroDivisionError, "float division by zero");
        return -1;
    }
    double n = fr[F_WGS84_A] / root;
    double dx = (n + alt) * clat * clon - fr[F_OX];
    double dy = (n + alt) * clat * slon - fr[F_OY];
    double dz = (n * (1.0 - fr[F_WGS84_E2]) + alt) * slat - fr[F_OZ];
    const double a = fr[F_A], b = fr[F_B], c = fr[F_C], d = fr[F_D], e = fr[F_E], f = fr[F_F];
    const double g = fr[F_G], h = fr[F_H], i = fr[F_I];
    double out_enu[3][3];
    out_enu[0][0] = a * dx + b * dy + c * dz;
    out_enu[0][1] = d * dx + e * dy + f * dz;
    out_enu[0][2] = g * dx + h * dy + i * dz;
    for (int k = 0; k < 2; k++) {
        double we_ = vecs[k][0], wn_ = vecs[k][1], wu = vecs[k][2];
        double tt = clat * wu - slat * wn_;
        double ex = clon * tt - slon * we_, ey = slon * tt + clon * we_, ez = slat * wu + clat * wn_;
        out_enu[k + 1][0] = a * ex + b * ey + c * ez;
        out_enu[k + 1][1] = d * ex + e * ey + f * ez;
        out_enu[k + 1][2] = g * ex + h * ey + i * ez;
    }
    /* wrap_2pi(psi) = psi % (2π) */
    double heading = py_mod(psi, 2.0 * M_PI);
    const double values[N_VALUES] = {t, lat_deg, lon_deg, alt, phi, theta, heading, p, q, r,
                                     vt * ft, alpha, beta, ail, elev, rud,
                                     rho * fr[F_SLUG_FT3_TO_KG_M3], -vd * ft};
    memcpy(out->v, values, sizeof values);
    memcpy(out->vec, out_enu, sizeof out->vec);
    out->throttles = throttles;
    return 0;
}

/* Aircraft.state's AircraftState, made as its frozen dataclass __init__ makes it. */
#define STATE_FIELDS(X)                                                                    \
    X(t_s) X(pos_enu_m) X(vel_enu_mps) X(lat_deg) X(lon_deg) X(alt_msl_m) X(roll_rad)      \
    X(pitch_rad) X(heading_rad) X(rates_radps) X(airspeed_mps) X(alpha_rad) X(beta_rad)    \
    X(controls) X(climb_mps) X(density_kgm3) X(wind_enu_mps)
#define CONTROLS_FIELDS(X) X(aileron_rad) X(elevator_rad) X(rudder_rad) X(throttle_norm)
#define ENUM_SF(n) SF_##n,
#define ENUM_CF(n) CF_##n,
enum { STATE_FIELDS(ENUM_SF) N_STATE_FIELDS };
enum { CONTROLS_FIELDS(ENUM_CF) N_CONTROLS_FIELDS };
#define NAME(n) #n,
static const char *state_field_names[] = {STATE_FIELDS(NAME)};
static const char *controls_field_names[] = {CONTROLS_FIELDS(NAME)};

static PyObject *s_copy; /* "copy", interned */

/* A copy of the template array holding the three doubles. */
static PyObject *vector(PyObject *template, const double *xyz) {
    PyObject *a = PyObject_CallMethodNoArgs(template, s_copy);
    if (a == NULL) return NULL;
    Py_buffer view;
    if (PyObject_GetBuffer(a, &view, PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) {
        Py_DECREF(a);
        return NULL;
    }
    int ok = view.len == 3 * (Py_ssize_t)sizeof(double) && view.format != NULL
             && strcmp(view.format, "d") == 0;
    if (ok) memcpy(view.buf, xyz, 3 * sizeof(double));
    PyBuffer_Release(&view);
    if (!ok) {
        Py_DECREF(a);
        PyErr_SetString(PyExc_ValueError, "state(): layout: the template is not 3 float64s");
        return NULL;
    }
    return a;
}

static PyObject *state_make(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 4 || !PyTuple_Check(args[3]) || PyTuple_GET_SIZE(args[3]) != 5) {
        PyErr_SetString(PyExc_TypeError, "state(getters, throttle_getters, frame, layout)");
        return NULL;
    }
    PyObject *layout = args[3];
    PyObject *template = PyTuple_GET_ITEM(layout, 4);
    Reading g;
    if (compute(args, 3, &g) < 0) return NULL;
    const double *x = g.v;
    PyObject *cv[N_CONTROLS_FIELDS] = {PyFloat_FromDouble(x[V_AIL]),
                                       PyFloat_FromDouble(x[V_ELEV]),
                                       PyFloat_FromDouble(x[V_RUD]), g.throttles};
    PyObject *controls = new_instance(PyTuple_GET_ITEM(layout, 1), PyTuple_GET_ITEM(layout, 3),
                                      cv, N_CONTROLS_FIELDS);
    const double rates[3] = {x[V_P], x[V_Q], x[V_R]};
    PyObject *sv[N_STATE_FIELDS] = {
        [SF_t_s] = PyFloat_FromDouble(x[V_T]),
        [SF_pos_enu_m] = vector(template, g.vec[0]),
        [SF_vel_enu_mps] = vector(template, g.vec[1]),
        [SF_lat_deg] = PyFloat_FromDouble(x[V_LAT]),
        [SF_lon_deg] = PyFloat_FromDouble(x[V_LON]),
        [SF_alt_msl_m] = PyFloat_FromDouble(x[V_ALT]),
        [SF_roll_rad] = PyFloat_FromDouble(x[V_PHI]),
        [SF_pitch_rad] = PyFloat_FromDouble(x[V_THETA]),
        [SF_heading_rad] = PyFloat_FromDouble(x[V_HEADING]),
        [SF_rates_radps] = vector(template, rates),
        [SF_airspeed_mps] = PyFloat_FromDouble(x[V_VT]),
        [SF_alpha_rad] = PyFloat_FromDouble(x[V_ALPHA]),
        [SF_beta_rad] = PyFloat_FromDouble(x[V_BETA]),
        [SF_controls] = controls,
        [SF_climb_mps] = PyFloat_FromDouble(x[V_CLIMB]),
        [SF_density_kgm3] = PyFloat_FromDouble(x[V_RHO]),
        [SF_wind_enu_mps] = vector(template, g.vec[2]),
    };
    return new_instance(PyTuple_GET_ITEM(layout, 0), PyTuple_GET_ITEM(layout, 2), sv,
                        N_STATE_FIELDS);
}

static PyMethodDef methods[] = {
    {"state", (PyCFunction)(void (*)(void))state_make, METH_FASTCALL,
     "state(getters, throttle_getters, frame, layout) -> the AircraftState (see the module)."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_state_read",
                                    "The per-tick state read, compiled.", -1, methods};

PyMODINIT_FUNC PyInit__state_read(void) {
    s_copy = PyUnicode_InternFromString("copy");
    if (s_copy == NULL) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    const char *keys[] = {"FRAME_NAMES", "STATE_FIELDS", "CONTROLS_FIELDS"};
    PyObject *values[] = {name_tuple(frame_names, N_FRAME),
                          name_tuple(state_field_names, N_STATE_FIELDS),
                          name_tuple(controls_field_names, N_CONTROLS_FIELDS)};
    if (add_constants(m, 3, keys, values) < 0
        || PyModule_AddIntConstant(m, "N_PROPS", N_PROPS) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
