/*
 * The smoothed references at one time, compiled: harness.smooth.reference.ScalarReference.at
 * (its components' Component.at summed in order) and harness.smooth.flight.FlightReference.at
 * (flight_sample from the flat outputs), operation for operation (held to them bit for bit by
 * tests/smooth/test_reference_step.py).
 *
 * A reference is passed as its initial value and an array('d') of its components, four
 * doubles each: shape (0 a step, 1 a slope change), t0 [s], size, omega_n [rad/s].
 *   scalar_at(components, initial, t) -> (value, rate, accel, jerk)
 *   scalar_eval(components, initial, times, out) -> None: ScalarReference.eval_reference at
 *             N times (a buffer of N doubles), written into out (4 N doubles: value, rate,
 *             accel and jerk rows), numpy's element-wise operations in numpy's order
 *             (its exp the C library's, as numpy's float64 exp is except where numpy
 *             dispatches its own AVX-512 one: the bit test checks which first)
 *   heading_max_ratio(components, initial, times, airspeed, g, rate_bound, roll_rate_max)
 *             -> float(np.max(HeadingLimits.ratios(ScalarReference.eval(times)))): the
 *             evaluation above, then the limits' element-wise arithmetic in numpy's order
 *             (rate_bound inf: no rate term; roll_rate_max None: no roll-rate term), NaN
 *             propagated as np.maximum and np.max propagate it
 *   heading_keeps(components, initial, times, airspeed, g, rate_bound, roll_rate_max, use)
 *             -> heading_max_ratio(...) <= use, the samples taken in order and the first
 *             one over ``use`` (or NaN) ending the pass: a stretch tried by the superposition
 *             is refused at the first sample that breaks a limit, without the rest; and one
 *             kept to a time past which every component's rate and acceleration only fall,
 *             with a bound on them within half the use, is kept without the rest
 *   course_drift(components, initial, t0, n, step, airspeed, alpha, g, speed_h, psi_i)
 *             -> harness.plan.dgg.track.turn_drift_m of the follower's predicted course
 *             (harness.pilots.follower.PredictedCourse): at t0 + i step (i < n) the course
 *             value - alpha * (x / sqrt(1 + x x)), x = airspeed rate / g, then
 *             float(np.sum(-(across - across[-1]) * step)) of across = speed_h
 *             sin(course - psi_i), the sum in numpy's pairwise order
 *   flight_at(t, g, airspeed, airspeed0, heading, heading0, pitch, pitch0, altitude,
 *             altitude0[, layout]) -> the 17 fields of FlightSample, in its order (pitch or
 *             altitude None: NaN in the sample); with ``layout`` (harness.values
 *             .compiled_layout of FlightSample) the FlightSample itself
 */
#include "../_compiled.h"

enum { OK = 0, ERR_ZERO_DIVISION, ERR_RANGE };

static inline double py_div(int *err, double a, double b) {
    if (b == 0.0) {
        if (!*err) *err = ERR_ZERO_DIVISION;
        return NAN;
    }
    return a / b;
}

/* CPython's float_pow for w ** 3 (w > 0 here: the components' natural frequencies) */
static inline double cube(int *err, double w) {
    if (isnan(w) || !isfinite(w) || w == 0.0) return pow(w, 3.0);
    double x = w < 0.0 ? -w : w;
    if (x == 1.0) return w < 0.0 ? -1.0 : 1.0;
    double r = pow(x, 3.0);
    if (isinf(r) && !*err) *err = ERR_RANGE;
    return w < 0.0 ? -r : r;
}

/* math.exp: OverflowError on an infinite result from a finite argument */
static inline double m_exp(int *err, double x) {
    double r = exp(x);
    if (isinf(r) && isfinite(x) && !*err) *err = ERR_RANGE;
    return r;
}

/* ScalarReference.at over n components c[4 n] */
static void scalar_at(int *err, const double *c, Py_ssize_t n, double initial, double t,
                      double out[4]) {
    double v = initial, r = 0.0, a = 0.0, j = 0.0;
    for (Py_ssize_t k = 0; k < n; k++) {
        const double *comp = c + 4 * k;
        double shape = comp[0], t0 = comp[1], size = comp[2], w = comp[3];
        if (t <= t0) break;
        /* Component.at */
        double dv, dr, da, dj;
        double tau = t - t0;
        if (tau <= 0.0) {
            dv = dr = da = dj = 0.0;
        } else {
            double e = m_exp(err, -w * tau);
            double wt = w * tau;
            double kk = size;
            if (shape == 0.0) {
                dv = kk * (1.0 - (1.0 + wt) * e);
                dr = kk * w * w * tau * e;
                da = kk * w * w * (1.0 - wt) * e;
                dj = kk * cube(err, w) * (wt - 2.0) * e;
            } else {
                dv = kk * (tau - py_div(err, 2.0, w) + (tau + py_div(err, 2.0, w)) * e);
                dr = kk * (1.0 - (1.0 + wt) * e);
                da = kk * w * w * tau * e;
                dj = kk * w * w * (1.0 - wt) * e;
            }
        }
        v += dv;
        r += dr;
        a += da;
        j += dj;
    }
    out[0] = v;
    out[1] = r;
    out[2] = a;
    out[3] = j;
}

/* np.maximum(x, 0.0): x when x >= 0 or x is NaN, else 0 (numpy's order of the test) */
static inline double np_max0(double x) { return (x >= 0.0 || isnan(x)) ? x : 0.0; }

/* ScalarReference.eval_reference over n components c[4 n] at times t[m]: out[4 m], rows of
 * m (value, rate, accel, jerk); Component.derivatives' array operations element by element */
static void scalar_eval(int *err, const double *c, Py_ssize_t n, double initial,
                        const double *t, Py_ssize_t m, double *out) {
    double *o0 = out, *o1 = out + m, *o2 = out + 2 * m, *o3 = out + 3 * m;
    for (Py_ssize_t i = 0; i < m; i++) {
        o0[i] = initial;
        o1[i] = o2[i] = o3[i] = 0.0;
    }
    for (Py_ssize_t k = 0; k < n; k++) {
        const double *comp = c + 4 * k;
        double t0 = comp[1], size = comp[2], w = comp[3];
        int step = comp[0] == 0.0;
        double neg_w = -w, ww = w * w;
        double w3 = step ? cube(err, w) : 0.0;
        double c2 = step ? 0.0 : py_div(err, 2.0, w);
        for (Py_ssize_t i = 0; i < m; i++) {
            double ti = t[i];
            double tau = np_max0(ti - t0);
            double e = exp(neg_w * tau);
            double wt = w * tau;
            double d0, d1, d2, d3;
            if (step) {
                d0 = 1.0 - (1.0 + wt) * e;
                d1 = ww * tau * e;
                d2 = ww * (1.0 - wt) * e;
                d3 = w3 * (wt - 2.0) * e;
            } else {
                d0 = (tau - c2) + (tau + c2) * e;
                d1 = 1.0 - (1.0 + wt) * e;
                d2 = ww * tau * e;
                d3 = ww * (1.0 - wt) * e;
            }
            d0 *= size;
            d1 *= size;
            d2 *= size;
            d3 *= size;
            if (ti < t0) d0 = d1 = d2 = d3 = 0.0;
            o0[i] = o0[i] + d0;
            o1[i] = o1[i] + d1;
            o2[i] = o2[i] + d2;
            o3[i] = o3[i] + d3;
        }
    }
}

/* the components' array of a reference (NULL view for None) */
static int components(PyObject *obj, Py_buffer *view, const double **c, Py_ssize_t *n) {
    if (double_buffer(obj, view, -1, 0, "components") < 0) return -1;
    if (view->len % (4 * (Py_ssize_t)sizeof(double))) {
        PyBuffer_Release(view);
        PyErr_SetString(PyExc_ValueError, "components: expected 4 doubles per component");
        return -1;
    }
    *c = view->buf;
    *n = view->len / (4 * (Py_ssize_t)sizeof(double));
    return 0;
}

/* a reference's components and a buffer of times (both views released on failure) */
static int components_and_times(PyObject *comps, PyObject *times_obj, Py_buffer *view,
                                const double **c, Py_ssize_t *n, Py_buffer *times) {
    if (components(comps, view, c, n) < 0) return -1;
    if (double_buffer(times_obj, times, -1, 0, "times") < 0) {
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

static PyObject *raise(int err) {
    if (err == ERR_ZERO_DIVISION)
        PyErr_SetString(PyExc_ZeroDivisionError, "float division by zero");
    else
        PyErr_SetString(PyExc_OverflowError, "math range error");
    return NULL;
}

static PyObject *py_scalar_at(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "scalar_at(components, initial, t)");
        return NULL;
    }
    double initial, t, out[4];
    if (arg_double(args[1], &initial) < 0 || arg_double(args[2], &t) < 0) return NULL;
    Py_buffer view;
    const double *c;
    Py_ssize_t n;
    if (components(args[0], &view, &c, &n) < 0) return NULL;
    int err = OK;
    scalar_at(&err, c, n, initial, t, out);
    PyBuffer_Release(&view);
    if (err) return raise(err);
    return Py_BuildValue("(dddd)", out[0], out[1], out[2], out[3]);
}

static PyObject *py_scalar_eval(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 4) {
        PyErr_SetString(PyExc_TypeError, "scalar_eval(components, initial, times, out)");
        return NULL;
    }
    double initial;
    if (arg_double(args[1], &initial) < 0) return NULL;
    Py_buffer view, times, out;
    const double *c;
    Py_ssize_t n;
    if (components_and_times(args[0], args[2], &view, &c, &n, &times) < 0) return NULL;
    Py_ssize_t m = times.len / (Py_ssize_t)sizeof(double);
    if (double_buffer(args[3], &out, 4 * m, 1, "out") < 0) {
        PyBuffer_Release(&times);
        PyBuffer_Release(&view);
        return NULL;
    }
    int err = OK;
    scalar_eval(&err, c, n, initial, times.buf, m, out.buf);
    PyBuffer_Release(&out);
    PyBuffer_Release(&times);
    PyBuffer_Release(&view);
    if (err) return raise(err);
    Py_RETURN_NONE;
}

/* flight_sample */
static PyObject *py_flight_at(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 10 && nargs != 11) {
        PyErr_SetString(PyExc_TypeError, "flight_at(t, g, airspeed, airspeed0, heading, "
                                         "heading0, pitch, pitch0, altitude, altitude0"
                                         "[, layout])");
        return NULL;
    }
    double t, g;
    if (arg_double(args[0], &t) < 0 || arg_double(args[1], &g) < 0) return NULL;
    double refs[4][4];
    int present[4];
    int err = OK;
    for (int k = 0; k < 4; k++) {
        PyObject *comps = args[2 + 2 * k];
        present[k] = comps != Py_None;
        if (!present[k]) continue;
        double initial;
        if (arg_double(args[3 + 2 * k], &initial) < 0) return NULL;
        Py_buffer view;
        const double *c;
        Py_ssize_t n;
        if (components(comps, &view, &c, &n) < 0) return NULL;
        scalar_at(&err, c, n, initial, t, refs[k]);
        PyBuffer_Release(&view);
    }
    if (!present[0] || !present[1]) {
        PyErr_SetString(PyExc_TypeError, "flight_at(): airspeed and heading are required");
        return NULL;
    }
    double v = refs[0][0], vd = refs[0][1], vdd = refs[0][2];
    double psi = refs[1][0], psi_d = refs[1][1], psi_dd = refs[1][2], psi_ddd = refs[1][3];
    double u = py_div(&err, v * psi_d, g);
    double u_d = py_div(&err, vd * psi_d + v * psi_dd, g);
    double u_dd = py_div(&err, vdd * psi_d + 2.0 * vd * psi_dd + v * psi_ddd, g);
    double k = 1.0 + u * u;
    double roll = atan(u), roll_d = py_div(&err, u_d, k);
    double roll_dd = py_div(&err, u_dd, k) - py_div(&err, 2.0 * u * u_d * u_d, k * k);
    double th = NAN, th_d = NAN, th_dd = NAN;
    if (present[2]) {
        th = refs[2][0];
        th_d = refs[2][1];
        th_dd = refs[2][2];
    }
    double h = NAN, h_d = NAN, gam = NAN, gam_d = NAN, gam_dd = NAN;
    if (present[3]) {
        h = refs[3][0];
        h_d = refs[3][1];
        double h_dd = refs[3][2], h_ddd = refs[3][3];
        double q = py_div(&err, h_d, v);
        double m = q < 0.999 ? q : 0.999;
        double s = m > -0.999 ? m : -0.999;
        gam = asin(s);
        double vc = v * cos(gam);
        gam_d = py_div(&err, h_dd - vd * s, vc);
        gam_dd = py_div(&err, h_ddd + v * gam_d * gam_d * s - vdd * s - 2.0 * vd * gam_d * cos(gam),
                        vc);
    }
    if (err) return raise(err);
    if (nargs == 11) { /* the FlightSample itself: layout = (FlightSample, its fields) */
        PyObject *layout = args[10];
        if (!PyTuple_Check(layout) || PyTuple_GET_SIZE(layout) != 2) {
            PyErr_SetString(PyExc_TypeError, "flight_at(): layout: (class, fields)");
            return NULL;
        }
        const double x[17] = {t, psi, psi_d, psi_dd, roll, roll_d, roll_dd, th, th_d, th_dd,
                              h, h_d, gam, gam_d, gam_dd, v, vd};
        PyObject *values[17];
        for (int k = 0; k < 17; k++) values[k] = PyFloat_FromDouble(x[k]);
        return new_instance(PyTuple_GET_ITEM(layout, 0), PyTuple_GET_ITEM(layout, 1), values, 17);
    }
    return Py_BuildValue("(ddddddddddddddddd)", t, psi, psi_d, psi_dd, roll, roll_d, roll_dd, th,
                         th_d, th_dd, h, h_d, gam, gam_d, gam_dd, v, vd);
}

/* np.maximum's (and np.max's) float rule: NaN in either gives NaN */
static inline double np_maximum(double a, double b) { return (a >= b || isnan(a)) ? a : b; }

/* the reference's four rows at m times into a new buffer (NULL with an exception set) */
static double *evaluated(const double *c, Py_ssize_t n, double initial, const double *t,
                         Py_ssize_t m) {
    double *buf = PyMem_Malloc((size_t)(4 * (m > 0 ? m : 1)) * sizeof(double));
    if (buf == NULL) {
        PyErr_NoMemory();
        return NULL;
    }
    int err = OK;
    scalar_eval(&err, c, n, initial, t, m, buf);
    if (err) {
        PyMem_Free(buf);
        raise(err);
        return NULL;
    }
    return buf;
}

/* A heading reference's limit check: its arguments (components, initial, times, airspeed, g,
 * rate_bound, roll_rate_max), the buffers held until heading_release */
typedef struct {
    double initial, v, g, rate_bound, roll_max;
    int has_roll, rate_on;
    const double *c, *t;
    Py_ssize_t n, m;
    Py_buffer view, times;
} HeadingCheck;

static int heading_parse(PyObject *const *args, HeadingCheck *h) {
    h->roll_max = 0.0;
    h->has_roll = args[6] != Py_None;
    if (arg_double(args[1], &h->initial) < 0 || arg_double(args[3], &h->v) < 0 ||
        arg_double(args[4], &h->g) < 0 || arg_double(args[5], &h->rate_bound) < 0 ||
        (h->has_roll && arg_double(args[6], &h->roll_max) < 0))
        return -1;
    if (components_and_times(args[0], args[2], &h->view, &h->c, &h->n, &h->times) < 0) return -1;
    h->t = h->times.buf;
    h->m = h->times.len / (Py_ssize_t)sizeof(double);
    h->rate_on = isfinite(h->rate_bound);
    return 0;
}

static void heading_release(HeadingCheck *h) {
    PyBuffer_Release(&h->times);
    PyBuffer_Release(&h->view);
}

/* HeadingLimits.ratios at one sample: np.maximum of the rate's and the roll rate's use */
static inline double heading_ratio(const HeadingCheck *h, double rate, double accel) {
    double r = 0.0;
    if (h->rate_on) r = np_maximum(r, fabs(rate) / h->rate_bound);
    if (h->has_roll) {
        double vr = h->v * rate;
        double roll_rate = h->v * h->g * accel / (h->g * h->g + vr * vr); /* eq. (76), corrected */
        r = np_maximum(r, fabs(roll_rate) / h->roll_max);
    }
    return r;
}

static PyObject *empty_grid(void) {
    PyErr_SetString(PyExc_ValueError,
                    "zero-size array to reduction operation maximum which has no identity");
    return NULL;
}

static PyObject *py_heading_max_ratio(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError, "heading_max_ratio(components, initial, times, "
                                         "airspeed, g, rate_bound, roll_rate_max)");
        return NULL;
    }
    HeadingCheck h;
    if (heading_parse(args, &h) < 0) return NULL;
    Py_ssize_t m = h.m;
    double *buf = m > 0 ? evaluated(h.c, h.n, h.initial, h.t, m) : NULL;
    heading_release(&h);
    if (m == 0) return empty_grid();
    if (buf == NULL) return NULL;
    const double *rate = buf + m, *accel = buf + 2 * m;
    double worst = 0.0;
    for (Py_ssize_t i = 0; i < m; i++) {
        double r = heading_ratio(&h, rate[i], accel[i]);
        worst = i == 0 ? r : np_maximum(worst, r);
    }
    PyMem_Free(buf);
    return PyFloat_FromDouble(worst);
}

/* The errors scalar_eval raises for n components (a step's w ** 3 overflowing, a slope
 * change's 2 / w dividing by zero), found before any sample is evaluated */
static int component_errors(const double *c, Py_ssize_t n) {
    int err = OK;
    for (Py_ssize_t k = 0; k < n; k++) {
        const double *comp = c + 4 * k;
        if (comp[0] == 0.0)
            (void)cube(&err, comp[3]);
        else
            (void)py_div(&err, 2.0, comp[3]);
    }
    return err;
}

/* scalar_eval's rate and acceleration rows at one time (its operations, its order) */
static inline void rate_accel_at(const double *c, Py_ssize_t n, double ti, double *rate,
                                 double *accel) {
    double r = 0.0, a = 0.0;
    for (Py_ssize_t k = 0; k < n; k++) {
        const double *comp = c + 4 * k;
        double t0 = comp[1], size = comp[2], w = comp[3];
        double tau = np_max0(ti - t0);
        double e = exp(-w * tau);
        double wt = w * tau, ww = w * w;
        double d1, d2;
        if (comp[0] == 0.0) {
            d1 = ww * tau * e;
            d2 = ww * (1.0 - wt) * e;
        } else {
            d1 = 1.0 - (1.0 + wt) * e;
            d2 = ww * tau * e;
        }
        d1 *= size;
        d2 *= size;
        if (ti < t0) d1 = d2 = 0.0;
        r = r + d1;
        a = a + d2;
    }
    *rate = r;
    *accel = a;
}

/* scalar_eval's value and rate rows at one time (c2[k]: 2 / w of a slope change) */
static inline void value_rate_at(const double *c, const double *c2, Py_ssize_t n,
                                 double initial, double ti, double *value, double *rate) {
    double v = initial, r = 0.0;
    for (Py_ssize_t k = 0; k < n; k++) {
        const double *comp = c + 4 * k;
        double t0 = comp[1], size = comp[2], w = comp[3];
        double tau = np_max0(ti - t0);
        double e = exp(-w * tau);
        double wt = w * tau;
        double d0, d1;
        if (comp[0] == 0.0) {
            d0 = 1.0 - (1.0 + wt) * e;
            d1 = w * w * tau * e;
        } else {
            d0 = (tau - c2[k]) + (tau + c2[k]) * e;
            d1 = 1.0 - (1.0 + wt) * e;
        }
        d0 *= size;
        d1 *= size;
        if (ti < t0) d0 = d1 = 0.0;
        v = v + d0;
        r = r + d1;
    }
    *value = v;
    *rate = r;
}

/* Whether every time after ti keeps the limits with a use of at most ``use``, proved without
 * evaluating them: every component a step started at least 2.5 / w before ti, past the peaks
 * of its rate and acceleration, whose magnitudes only fall from there (|Δ| w² τ e^{-wτ} for
 * wτ > 1, |Δ| w² (wτ - 1) e^{-wτ} for wτ > 2), so that their sums at ti, R and A, bound
 * |rate| and |accel| at every later time, and the roll rate V g accel / (g² + (V rate)²) is at
 * most |V| A / g. The bound must be within half the use: the other half is room for the
 * rounding of the samples it stands for (a few units in their last place). */
static int tail_keeps(const HeadingCheck *h, double ti, double use) {
    if (!(h->g > 0.0) || (h->rate_on && !(h->rate_bound > 0.0)) ||
        (h->has_roll && !(h->roll_max > 0.0)))
        return 0;
    double rate = 0.0, accel = 0.0;
    for (Py_ssize_t k = 0; k < h->n; k++) {
        const double *comp = h->c + 4 * k;
        double tau = ti - comp[1], w = comp[3];
        if (comp[0] != 0.0 || !(w * tau >= 2.5)) return 0; /* a slope change's rate stays */
        double a = fabs(comp[2]) * w * w * exp(-w * tau);
        rate += a * tau;
        accel += a * (w * tau - 1.0);
    }
    double bound = 0.0;
    if (h->rate_on) bound = rate / h->rate_bound;
    if (h->has_roll) {
        double roll = fabs(h->v) * accel / h->g / h->roll_max;
        if (!(roll <= bound)) bound = roll;
    }
    return bound <= 0.5 * use;
}

static PyObject *py_heading_keeps(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 8) {
        PyErr_SetString(PyExc_TypeError, "heading_keeps(components, initial, times, airspeed, "
                                         "g, rate_bound, roll_rate_max, use)");
        return NULL;
    }
    double use;
    if (arg_double(args[7], &use) < 0) return NULL;
    HeadingCheck h;
    if (heading_parse(args, &h) < 0) return NULL;
    if (h.m == 0) {
        heading_release(&h);
        return empty_grid();
    }
    /* from `ordered` on the times are finite and never go back: past a sample whose tail
     * bound holds, the rest need no evaluation */
    const double *t = h.t;
    Py_ssize_t ordered = h.m;
    while (ordered > 0 && isfinite(t[ordered - 1]) && (ordered == h.m || t[ordered - 1] <= t[ordered]))
        ordered--;
    int err = component_errors(h.c, h.n);
    int keeps = 1;
    for (Py_ssize_t i = 0; i < h.m && keeps && !err; i++) {
        double rate, accel;
        rate_accel_at(h.c, h.n, t[i], &rate, &accel);
        keeps = heading_ratio(&h, rate, accel) <= use; /* NaN: not kept, as np.max's NaN */
        if (keeps && ((i + 1) & 31) == 0 && i + 1 >= ordered && i + 1 < h.m &&
            t[i + 1] >= t[i] && tail_keeps(&h, t[i], use))
            break;
    }
    heading_release(&h);
    if (err) return raise(err);
    return PyBool_FromLong(keeps);
}

/* numpy's pairwise summation of n contiguous doubles (its loops_utils.h.src, blocks of 128
 * unrolled by 8), as np.sum adds a float64 array: 0.0 + the pairwise sum */
static double pairwise_sum(const double *a, Py_ssize_t n) {
    if (n < 8) {
        double res = 0.0;
        for (Py_ssize_t i = 0; i < n; i++) res += a[i];
        return res;
    }
    if (n <= 128) {
        double r[8];
        for (int j = 0; j < 8; j++) r[j] = a[j];
        Py_ssize_t i;
        for (i = 8; i < n - (n % 8); i += 8)
            for (int j = 0; j < 8; j++) r[j] += a[i + j];
        double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        for (; i < n; i++) res += a[i];
        return res;
    }
    Py_ssize_t n2 = n / 2;
    n2 -= n2 % 8;
    return pairwise_sum(a, n2) + pairwise_sum(a + n2, n - n2);
}

static PyObject *py_course_drift(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 10) {
        PyErr_SetString(PyExc_TypeError, "course_drift(components, initial, t0, n, step, "
                                         "airspeed, alpha, g, speed_h, psi_i)");
        return NULL;
    }
    double initial, t0, step, v, alpha, g, speed_h, psi_i;
    if (arg_double(args[1], &initial) < 0 || arg_double(args[2], &t0) < 0) return NULL;
    Py_ssize_t m = PyLong_AsSsize_t(args[3]);
    if (m == -1 && PyErr_Occurred()) return NULL;
    if (arg_double(args[4], &step) < 0 || arg_double(args[5], &v) < 0 ||
        arg_double(args[6], &alpha) < 0 || arg_double(args[7], &g) < 0 ||
        arg_double(args[8], &speed_h) < 0 || arg_double(args[9], &psi_i) < 0)
        return NULL;
    if (m < 1) {
        PyErr_SetString(PyExc_ValueError, "course_drift: expected at least one sample");
        return NULL;
    }
    Py_buffer view;
    const double *c;
    Py_ssize_t n;
    if (components(args[0], &view, &c, &n) < 0) return NULL;
    double *buf = PyMem_Malloc((size_t)(m + (n > 0 ? n : 1)) * sizeof(double));
    if (buf == NULL) {
        PyBuffer_Release(&view);
        return PyErr_NoMemory();
    }
    double *across = buf, *c2 = buf + m;
    int err = component_errors(c, n);
    for (Py_ssize_t k = 0; k < n && !err; k++)
        c2[k] = c[4 * k] == 0.0 ? 0.0 : py_div(&err, 2.0, c[4 * k + 3]);
    double drift = 0.0;
    if (!err) {
        for (Py_ssize_t i = 0; i < m; i++) {
            double value, rate;
            /* np.arange(0.0, horizon, step): i * step; then t0 + that */
            value_rate_at(c, c2, n, initial, t0 + (double)i * step, &value, &rate);
            double x = v * rate / g;
            double course = value - alpha * (x / sqrt(1.0 + x * x));
            across[i] = speed_h * sin(course - psi_i);
        }
        double last = across[m - 1];
        for (Py_ssize_t i = 0; i < m; i++) across[i] = -(across[i] - last) * step;
        drift = 0.0 + pairwise_sum(across, m);
    }
    PyMem_Free(buf);
    PyBuffer_Release(&view);
    if (err) return raise(err);
    return PyFloat_FromDouble(drift);
}

static PyMethodDef methods[] = {
    {"scalar_at", (PyCFunction)(void (*)(void))py_scalar_at, METH_FASTCALL,
     "scalar_at(components, initial, t) -> (value, rate, accel, jerk)."},
    {"scalar_eval", (PyCFunction)(void (*)(void))py_scalar_eval, METH_FASTCALL,
     "scalar_eval(components, initial, times, out) -> None: the reference at the times."},
    {"heading_max_ratio", (PyCFunction)(void (*)(void))py_heading_max_ratio, METH_FASTCALL,
     "heading_max_ratio(components, initial, times, airspeed, g, rate_bound, roll_rate_max) "
     "-> the largest use of a heading reference's limits at the times."},
    {"heading_keeps", (PyCFunction)(void (*)(void))py_heading_keeps, METH_FASTCALL,
     "heading_keeps(components, initial, times, airspeed, g, rate_bound, roll_rate_max, use) "
     "-> whether a heading reference uses at most ``use`` of its limits at every time."},
    {"course_drift", (PyCFunction)(void (*)(void))py_course_drift, METH_FASTCALL,
     "course_drift(components, initial, t0, n, step, airspeed, alpha, g, speed_h, psi_i) "
     "-> the cross-track drift of a predicted turn [m]."},
    {"flight_at", (PyCFunction)(void (*)(void))py_flight_at, METH_FASTCALL,
     "flight_at(t, g, airspeed, airspeed0, heading, heading0, pitch, pitch0, altitude, "
     "altitude0[, layout]) -> FlightSample's fields, or with layout the FlightSample."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_reference_step",
                                    "The smoothed references, compiled.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__reference_step(void) {
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    if (add_constants(m, 0, NULL, NULL) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
