/*
 * The per-tick state read, compiled: harness.world.aircraft.Aircraft.state_reference's
 * property reads and unit conversions and harness.world.frames.EnuFrame.position_and_vectors,
 * operation for operation (held to them bit for bit by tests/world/test_state_read.py).
 *
 * read(getters, throttle_getters, frame) calls each JSBSim property node's bound
 * get_double_value in the order of aircraft._STATE_PROPS, converts as the Python does, and
 * returns (t, lat, lon, alt, roll, pitch, heading, p, q, r, airspeed, alpha, beta, aileron,
 * elevator, rudder, density, climb, pos, vel, wind, throttles): pos, vel and wind as
 * 3-tuples in the scenario's ENU frame, throttles a tuple. ``frame`` is an array('d') of
 * FRAME_NAMES: the frame's ECEF origin, its rotation's rows, WGS-84's a and e², and the
 * feet-to-metres and slug/ft³-to-kg/m³ factors.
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

static PyObject *triple(double a, double b, double c) { return Py_BuildValue("(ddd)", a, b, c); }

static PyObject *state_read(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 3 || !PyList_CheckExact(args[0]) || !PyList_CheckExact(args[1])) {
        PyErr_SetString(PyExc_TypeError, "read(getters: list, throttle_getters: list, frame)");
        return NULL;
    }
    if (PyList_GET_SIZE(args[0]) != N_PROPS) {
        PyErr_Format(PyExc_ValueError, "read(): expected %d getters", N_PROPS);
        return NULL;
    }
    Py_buffer view;
    if (double_buffer(args[2], &view, N_FRAME, 0, "frame") < 0) return NULL;
    double fr[N_FRAME];
    memcpy(fr, view.buf, sizeof fr);
    PyBuffer_Release(&view);

    double v[N_PROPS];
    if (call_doubles(args[0], v, N_PROPS) < 0) return NULL;
    Py_ssize_t n_thr = PyList_GET_SIZE(args[1]);
    PyObject *throttles = PyTuple_New(n_thr);
    if (throttles == NULL) return NULL;
    for (Py_ssize_t i = 0; i < n_thr; i++) {
        PyObject *x = PyObject_CallNoArgs(PyList_GET_ITEM(args[1], i));
        if (x == NULL) {
            Py_DECREF(throttles);
            return NULL;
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
        return NULL;
    }
    if (root == 0.0) {
        Py_DECREF(throttles);
        PyErr_SetString(PyExc_ZeroDivisionError, "float division by zero");
        return NULL;
    }
    double n = fr[F_WGS84_A] / root;
    double dx = (n + alt) * clat * clon - fr[F_OX];
    double dy = (n + alt) * clat * slon - fr[F_OY];
    double dz = (n * (1.0 - fr[F_WGS84_E2]) + alt) * slat - fr[F_OZ];
    const double a = fr[F_A], b = fr[F_B], c = fr[F_C], d = fr[F_D], e = fr[F_E], f = fr[F_F];
    const double g = fr[F_G], h = fr[F_H], i = fr[F_I];
    double out[3][3];
    out[0][0] = a * dx + b * dy + c * dz;
    out[0][1] = d * dx + e * dy + f * dz;
    out[0][2] = g * dx + h * dy + i * dz;
    for (int k = 0; k < 2; k++) {
        double we_ = vecs[k][0], wn_ = vecs[k][1], wu = vecs[k][2];
        double tt = clat * wu - slat * wn_;
        double ex = clon * tt - slon * we_, ey = slon * tt + clon * we_, ez = slat * wu + clat * wn_;
        out[k + 1][0] = a * ex + b * ey + c * ez;
        out[k + 1][1] = d * ex + e * ey + f * ez;
        out[k + 1][2] = g * ex + h * ey + i * ez;
    }
    PyObject *pos = triple(out[0][0], out[0][1], out[0][2]);
    PyObject *vel = triple(out[1][0], out[1][1], out[1][2]);
    PyObject *wind = triple(out[2][0], out[2][1], out[2][2]);
    if (pos == NULL || vel == NULL || wind == NULL) {
        Py_XDECREF(pos);
        Py_XDECREF(vel);
        Py_XDECREF(wind);
        Py_DECREF(throttles);
        return NULL;
    }
    /* wrap_2pi(psi) = psi % (2π) */
    double heading = py_mod(psi, 2.0 * M_PI);
    return Py_BuildValue("(dddddddddddddddddd" "NNNN)", t, lat_deg, lon_deg, alt, phi, theta,
                         heading, p, q, r, vt * ft, alpha, beta, ail, elev, rud,
                         rho * fr[F_SLUG_FT3_TO_KG_M3], -vd * ft, pos, vel, wind, throttles);
}

static PyMethodDef methods[] = {
    {"read", (PyCFunction)(void (*)(void))state_read, METH_FASTCALL,
     "read(getters, throttle_getters, frame) -> the state's values (see the module)."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_state_read",
                                    "The per-tick state read, compiled.", -1, methods};

PyMODINIT_FUNC PyInit__state_read(void) {
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    const char *keys[] = {"FRAME_NAMES"};
    PyObject *values[] = {name_tuple(frame_names, N_FRAME)};
    if (add_constants(m, 1, keys, values) < 0
        || PyModule_AddIntConstant(m, "N_PROPS", N_PROPS) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
