/*
 * One sample of one pair's separation minima, compiled: harness.metrics.pair_tracker
 * ._PairTracker.update (with _tau3, tau_from_products_one_s, _fraction_within_xyz and
 * harness.metrics.wellclear.loss_of_well_clear), operation for operation (held to it bit
 * for bit by tests/metrics/test_separation_step.py).
 *
 * tick(flat, a, b): ``a`` and ``b`` are the two aircraft's states (AircraftState: t_s,
 * pos_enu_m, alt_msl_m, vel_enu_mps); ``flat`` is an array('d') of FLAT_NAMES, updated in
 * place: the previous sample, the minima so far and their times, the first times and the
 * totals (a NaN time is None), then the parameters the pair is judged by (set once).
 */
#include "../_compiled.h"

#define FLAT(X)                                                                            \
    X(HAS_PREV) X(T0) X(PA0_E) X(PA0_N) X(PA0_U) X(PB0_E) X(PB0_N) X(PB0_U) X(Z0)          \
    X(H_M) X(H_T) X(V_M) X(V_T) X(D3_M) X(D3_T) X(CPA_A_E) X(CPA_A_N) X(CPA_A_U)          \
    X(CPA_B_E) X(CPA_B_N) X(CPA_B_U) X(T_NMAC) X(T_LOWC) X(TIME_LOWC) X(T_LOWC_SUAS)      \
    X(TIME_LOWC_SUAS) X(TIME_LOST)                                                         \
    X(LOSS_THRESHOLD) X(NMAC_H) X(NMAC_V) X(SUAS_H) X(SUAS_V) X(DMOD) X(HMD) X(WC_H)       \
    X(TAU_MOD) X(REL_SPEED_EPS)

#define ENUM_F(n) F_##n,
enum { FLAT(ENUM_F) N_FLAT };
#define NAME(n) #n,
static const char *flat_names[] = {FLAT(NAME)};

static PyObject *s_t, *s_pos, *s_alt, *s_vel; /* interned attribute names */

/* tau_from_products_one_s */
static inline double tau_one(double rv, double vv, double eps) {
    if (!(vv >= eps)) return 0.0;
    return -rv / vv;
}

static inline double clip01(double s) { return py_min(1.0, py_max(0.0, s)); }

/* _fraction_within_xyz */
static double fraction_within(double x, double y, double z, double u, double v, double w,
                              double radius) {
    double a = u * u + v * v + w * w;
    double b = 2.0 * (x * u + y * v + z * w);
    double c = (x * x + y * y + z * z) - radius * radius;
    if (a <= 0.0) return c < 0.0 ? 1.0 : 0.0;
    double disc = b * b - 4.0 * a * c;
    if (disc <= 0.0) return 0.0;
    double root = sqrt(disc);
    double lo = (-b - root) / (2.0 * a), hi = (-b + root) / (2.0 * a);
    return py_max(0.0, py_min(1.0, hi) - py_max(0.0, lo));
}

/* loss_of_well_clear */
static int lowc(double sx, double sy, double sz, double vx, double vy, const double *f) {
    if (fabs(sz) > f[F_WC_H]) return 0;
    double s2 = sx * sx + sy * sy;
    if (s2 <= f[F_DMOD] * f[F_DMOD]) return 1;
    double sv = sx * vx + sy * vy;
    if (sv >= 0.0) return 0;
    double tau = (f[F_DMOD] * f[F_DMOD] - s2) / sv;
    if (tau > f[F_TAU_MOD]) return 0;
    double t = -sv / (vx * vx + vy * vy);
    double hx = sx + t * vx, hy = sy + t * vy;
    return hx * hx + hy * hy <= f[F_HMD] * f[F_HMD];
}

/* Three doubles of a state's vector attribute (a float64 array, or any sequence of floats). */
static int vec3(PyObject *state, PyObject *name, double *out) {
    PyObject *v = PyObject_GetAttr(state, name);
    if (v == NULL) return -1;
    Py_buffer view;
    int rc = -1;
    if (PyObject_CheckBuffer(v) && PyObject_GetBuffer(v, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) == 0) {
        if (view.itemsize == (Py_ssize_t)sizeof(double) && view.format != NULL
            && strcmp(view.format, "d") == 0 && view.len == 3 * (Py_ssize_t)sizeof(double)) {
            memcpy(out, view.buf, 3 * sizeof(double));
            rc = 0;
        }
        PyBuffer_Release(&view);
    } else {
        PyErr_Clear();
    }
    if (rc < 0) {
        PyObject *seq = PySequence_Fast(v, "a state's vector: expected 3 floats");
        if (seq != NULL && PySequence_Fast_GET_SIZE(seq) == 3) {
            rc = 0;
            for (int k = 0; k < 3 && rc == 0; k++)
                rc = arg_double(PySequence_Fast_GET_ITEM(seq, k), &out[k]);
        } else if (seq != NULL) {
            PyErr_SetString(PyExc_ValueError, "a state's vector: expected 3 floats");
        }
        Py_XDECREF(seq);
    }
    Py_DECREF(v);
    return rc;
}

static int scalar(PyObject *state, PyObject *name, double *out) {
    PyObject *v = PyObject_GetAttr(state, name);
    if (v == NULL) return -1;
    int rc = arg_double(v, out);
    Py_DECREF(v);
    return rc;
}

static PyObject *tick(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "tick(flat, a, b)");
        return NULL;
    }
    double t1, alt_a, alt_b, pa1[3], pb1[3], va[3], vb[3];
    if (scalar(args[1], s_t, &t1) < 0 || vec3(args[1], s_pos, pa1) < 0
        || vec3(args[2], s_pos, pb1) < 0 || scalar(args[1], s_alt, &alt_a) < 0
        || scalar(args[2], s_alt, &alt_b) < 0)
        return NULL;
    Py_buffer view;
    if (double_buffer(args[0], &view, N_FLAT, 1, "flat") < 0) return NULL;
    double *f = view.buf;
    double dz1 = alt_b - alt_a;
    if (f[F_HAS_PREV] == 0.0) {
        f[F_HAS_PREV] = 1.0;
        f[F_T0] = t1;
        memcpy(f + F_PA0_E, pa1, sizeof pa1);
        memcpy(f + F_PB0_E, pb1, sizeof pb1);
        f[F_Z0] = dz1;
    }
    double t0 = f[F_T0], pa0[3], pb0[3], z0 = f[F_Z0];
    memcpy(pa0, f + F_PA0_E, sizeof pa0);
    memcpy(pb0, f + F_PB0_E, sizeof pb0);
    f[F_T0] = t1;
    memcpy(f + F_PA0_E, pa1, sizeof pa1);
    memcpy(f + F_PB0_E, pb1, sizeof pb1);
    f[F_Z0] = dz1;

    double dt = t1 - t0;
    double x0 = pb0[0] - pa0[0], y0 = pb0[1] - pa0[1], w0 = pb0[2] - pa0[2];
    double x1 = pb1[0] - pa1[0], y1 = pb1[1] - pa1[1], w1 = pb1[2] - pa1[2];
    double dx = x1 - x0, dy = y1 - y0, dw = w1 - w0;
    double half = 0.5 * sqrt(dx * dx + dy * dy + dw * dw);
    double near3 = py_min(sqrt(x0 * x0 + y0 * y0 + w0 * w0), sqrt(x1 * x1 + y1 * y1 + w1 * w1))
                   - half;
    double nearh = py_min(sqrt(x0 * x0 + y0 * y0), sqrt(x1 * x1 + y1 * y1)) - half;
    const double eps = f[F_REL_SPEED_EPS];
    if (near3 <= py_max(f[F_D3_M], f[F_LOSS_THRESHOLD])) {
        double s3 = clip01(tau_one(x0 * dx + y0 * dy + w0 * dw, dx * dx + dy * dy + dw * dw, eps));
        double ex = x0 + s3 * dx, ey = y0 + s3 * dy, ew = w0 + s3 * dw;
        double d3 = sqrt(ex * ex + ey * ey + ew * ew);
        f[F_TIME_LOST] += dt * fraction_within(x0, y0, w0, dx, dy, dw, f[F_LOSS_THRESHOLD]);
        if (d3 < f[F_D3_M]) {
            f[F_D3_M] = d3;
            f[F_D3_T] = t0 + s3 * dt;
            for (int k = 0; k < 3; k++) {
                f[F_CPA_A_E + k] = pa0[k] + s3 * (pa1[k] - pa0[k]);
                f[F_CPA_B_E + k] = pb0[k] + s3 * (pb1[k] - pb0[k]);
            }
        }
    }
    double dh = INFINITY;
    if (nearh <= py_max(f[F_H_M], f[F_NMAC_H])) {
        double sh = clip01(tau_one(x0 * dx + y0 * dy, dx * dx + dy * dy, eps));
        double ex = x0 + sh * dx, ey = y0 + sh * dy;
        dh = sqrt(ex * ex + ey * ey);
        if (dh < f[F_H_M]) {
            f[F_H_M] = dh;
            f[F_H_T] = t0 + sh * dt;
        }
    }
    double z1 = dz1, sv, dv;
    if (z0 * z1 <= 0.0 && z0 != z1) {
        sv = z0 / (z0 - z1);
        dv = 0.0;
    } else if (fabs(z0) <= fabs(z1)) {
        sv = 0.0;
        dv = fabs(z0);
    } else {
        sv = 1.0;
        dv = fabs(z1);
    }
    if (dv < f[F_V_M]) {
        f[F_V_M] = dv;
        f[F_V_T] = t0 + sv * dt;
    }
    if (isnan(f[F_T_NMAC]) && dh < f[F_NMAC_H] && py_min(fabs(z0), fabs(z1)) < f[F_NMAC_V])
        f[F_T_NMAC] = t1;
    if (vec3(args[1], s_vel, va) < 0 || vec3(args[2], s_vel, vb) < 0) {
        PyBuffer_Release(&view);
        return NULL;
    }
    if (lowc(x1, y1, dz1, vb[0] - va[0], vb[1] - va[1], f)) {
        if (isnan(f[F_T_LOWC])) f[F_T_LOWC] = t1;
        f[F_TIME_LOWC] += dt;
    }
    if (fabs(dz1) < f[F_SUAS_V] && sqrt(x1 * x1 + y1 * y1) < f[F_SUAS_H]) {
        if (isnan(f[F_T_LOWC_SUAS])) f[F_T_LOWC_SUAS] = t1;
        f[F_TIME_LOWC_SUAS] += dt;
    }
    PyBuffer_Release(&view);
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"tick", (PyCFunction)(void (*)(void))tick, METH_FASTCALL,
     "tick(flat, a, b): one sample of one pair's separation minima."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_separation_step",
                                    "One pair's separation minima per sample, compiled.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__separation_step(void) {
    s_t = PyUnicode_InternFromString("t_s");
    s_pos = PyUnicode_InternFromString("pos_enu_m");
    s_alt = PyUnicode_InternFromString("alt_msl_m");
    s_vel = PyUnicode_InternFromString("vel_enu_mps");
    if (s_t == NULL || s_pos == NULL || s_alt == NULL || s_vel == NULL) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    const char *keys[] = {"FLAT_NAMES"};
    PyObject *values[] = {name_tuple(flat_names, N_FLAT)};
    if (add_constants(m, 1, keys, values) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
