/*
 * The energy-based controller's tick, compiled: harness.control.controller's
 * EnergyController.update for the RCAM model (harness.control.rcam), operation for operation.
 *
 * The Python code is the reference; this file is a second implementation of it, held to it
 * bit for bit by tests/control/test_energy_step.py. Each block names the Python function it
 * follows. Every floating-point operation is the one Python performs, in the order it
 * performs them (hatch_build.py compiles with no contraction into fused multiply-adds and no
 * fast-math): Python's max/min (the first argument kept unless the second compares greater or
 * smaller), its float modulo, its x ** n (CPython's pow of |x|, negated for an odd n) and the
 * errors its math functions and divisions raise.
 *
 * One call, step(params, state, inputs...), does one control tick:
 *   params  array('d') of PARAM_NAMES: the model's constants, the gains, the limits, the trim;
 *   state   array('d') of STATE_NAMES: the integrals, filters, observers and the last
 *           surfaces, updated in place;
 *   inputs  the floats of INPUT_NAMES: the measurement (its Euler rates computed here, as
 *           Measurement.__post_init__ computes them), the reference sample and the tick;
 * and returns the 11 floats of OUTPUT_NAMES (the clipped surfaces, the demand, the pitch
 * reference). The *_NAMES tuples are exported so that the Python side packs by name. With
 * one more argument, the harness.values.compiled_layout of ControlOutput, Surfaces and
 * PitchReference, it returns the ControlOutput itself, made as the dataclasses make it.
 */
#include "../_compiled.h"

/* ---- names (the order is the arrays' layout) ---------------------------------------- */

#define PARAMS(X)                                                                          \
    X(G_MPS2) X(MASS_KG) X(WING_AREA_M2) X(IX) X(IY) X(IZ) X(IXZ)                          \
    X(ALPHA_L0_RAD) X(ALPHA_SWITCH_RAD) X(N_LIFT) X(A3) X(A2) X(A1) X(A0) X(DEPS_DALPHA)   \
    X(ST_M2) X(S_M2) X(LT_M) X(CBAR_M) X(TAIL_VOLUME) X(CMQ) X(CG_DX) X(CG_DY) X(CG_DZ)    \
    X(TAIL_LIFT) X(THRUST_ARM_M) X(N_ENGINES) X(THRUST_N_PER_KG_RAD) X(THRUST_PER_THROTTLE_N)     \
    X(PITCH_ZETA) X(PITCH_KD) X(PITCH_KI) X(THROTTLE_PITCH) X(THROTTLE_PITCH_RATE)         \
    X(SPEED_KDS) X(GUST_SPEED_KDS) X(SPEED_KI) X(THRUST_FILTER_TAU)                        \
    X(GUST_THRUST_FILTER_TAU) X(IDLE_RESERVE) X(FULL_RESERVE) X(RESERVE_PITCH_GAIN)        \
    X(PITCH_RATE_MARGIN) X(ALT_K1) X(ALT_K2) X(ALT_INTEGRAL_SCALE) X(ALT_K3) X(ALT_K4)     \
    X(ROLL_KP) X(ROLL_KD) X(HEADING_KP) X(HEADING_KD) X(LATERAL_OBSERVER_TAU)              \
    X(PITCH_OBSERVER_TAU) X(ELEVATOR_MIN) X(ELEVATOR_MAX) X(AILERON_MAX) X(RUDDER_MAX)     \
    X(THROTTLE_LO) X(THROTTLE_HI) X(PITCH_RATE_MAX) X(TRIM_ALPHA) X(CL_TRIM)               \
    X(PITCH_INTEGRAL_MAX) X(TANH_ARG_MAX)

#define STATE(X)                                                                           \
    X(LAST_ELEVATOR)                                                                       \
    X(LAT_EST_P) X(LAT_EST_R) X(LAT_HAS_LAST) X(LAT_P0) X(LAT_R0) X(LAT_PD) X(LAT_RD)       \
    X(PIT_EST_P) X(PIT_EST_R) X(PIT_HAS_LAST) X(PIT_P0) X(PIT_R0) X(PIT_PD) X(PIT_RD)       \
    X(SPEED_INTEGRAL) X(ALTITUDE_INTEGRAL) X(PITCH_INTEGRAL)                               \
    X(ACCEL_FILTERED_SET) X(ACCEL_FILTERED) X(LOAD_FILTERED_SET) X(LOAD_FILTERED)          \
    X(RESERVE_SURPLUS)

#define INPUTS(X)                                                                          \
    X(M_AIRSPEED) X(M_ALPHA) X(M_BETA) X(M_ROLL) X(M_PITCH) X(M_HEADING) X(M_P) X(M_Q)     \
    X(M_R) X(M_ALTITUDE) X(M_CLIMB_RATE)                                                   \
    X(M_DENSITY) X(M_GUST_AIRSPEED) X(M_GUST_ALPHA) X(M_AIR_MOVING) X(M_STEADY_UP)         \
    X(R_PITCH) X(R_PITCH_RATE) X(R_PITCH_ACCEL) X(R_GAMMA) X(R_GAMMA_RATE)                 \
    X(R_GAMMA_ACCEL) X(R_ROLL) X(R_ROLL_RATE) X(R_ROLL_ACCEL) X(R_HEADING)                 \
    X(R_HEADING_RATE) X(R_HEADING_ACCEL) X(R_AIRSPEED) X(R_AIRSPEED_RATE) X(R_ALTITUDE)    \
    X(R_ALTITUDE_RATE) X(DT)

#define OUTPUTS(X)                                                                         \
    X(ELEVATOR) X(AILERON) X(RUDDER) X(THROTTLE) X(DEMAND_ELEVATOR) X(DEMAND_AILERON)      \
    X(DEMAND_RUDDER) X(DEMAND_THROTTLE) X(PITCH_REF) X(PITCH_REF_RATE) X(PITCH_REF_ACCEL)

#define ENUM_P(n) P_##n,
#define ENUM_S(n) S_##n,
#define ENUM_I(n) I_##n,
#define ENUM_O(n) O_##n,
enum { PARAMS(ENUM_P) N_PARAMS };
enum { STATE(ENUM_S) N_STATE };
enum { INPUTS(ENUM_I) N_INPUTS };
enum { OUTPUTS(ENUM_O) N_OUTPUTS };
#define NAME(n) #n,
static const char *param_names[] = {PARAMS(NAME)};
static const char *state_names[] = {STATE(NAME)};
static const char *input_names[] = {INPUTS(NAME)};
static const char *output_names[] = {OUTPUTS(NAME)};

/* ---- Python's float semantics --------------------------------------------------------- */

enum { OK = 0, ERR_ZERO_DIVISION, ERR_DOMAIN, ERR_RANGE };

typedef struct {
    const double *p; /* params */
    double *s;       /* state */
    const double *in;
    int err;
    double roll_rate, pitch_rate, heading_rate; /* the Euler rates of the measurement */
} Tick;

/* a / b, ZeroDivisionError on b == 0. */
static inline double py_div(Tick *t, double a, double b) {
    if (b == 0.0) {
        if (!t->err) t->err = ERR_ZERO_DIVISION;
        return NAN;
    }
    return a / b;
}

/* CPython's float_pow for an integral exponent n (2 or 3 here): pow(|x|, n), negated for an
   odd n and a negative x; OverflowError on an infinite result from a finite x. */
static double py_pow_int(Tick *t, double x, double n) {
    if (n == 0.0) return 1.0;
    if (isnan(x)) return x;
    if (!isfinite(x)) return pow(x, n);
    if (x == 0.0) return pow(x, n);
    int negate = 0;
    if (x < 0.0) {
        x = -x;
        negate = fmod(fabs(n), 2.0) == 1.0;
    }
    if (x == 1.0) return negate ? -1.0 : 1.0;
    double r = pow(x, n);
    if (isinf(r)) {
        if (!t->err) t->err = ERR_RANGE;
    }
    return negate ? -r : r;
}

/* math.sin/cos/tan/asin/tanh: ValueError where a non-NaN argument gives NaN. */
static inline double m_check(Tick *t, double x, double r) {
    if (isnan(r) && !isnan(x) && !t->err) t->err = ERR_DOMAIN;
    return r;
}
#define M_SIN(t, x) m_check((t), (x), sin(x))
#define M_COS(t, x) m_check((t), (x), cos(x))
#define M_TAN(t, x) m_check((t), (x), tan(x))
#define M_ASIN(t, x) m_check((t), (x), asin(x))

#define P(n) (t->p[P_##n])
#define S(n) (t->s[S_##n])
#define IN(n) (t->in[I_##n])

/* ---- harness.control.rcam.RcamModel --------------------------------------------------- */

typedef struct {
    double airspeed, alpha, beta, p, q, r, density;
} Condition;

/* wing_body_lift */
static double wing_body_lift(Tick *t, double a) {
    if (a <= P(ALPHA_SWITCH_RAD)) return P(N_LIFT) * (a - P(ALPHA_L0_RAD));
    return P(A3) * py_pow_int(t, a, 3.0) + P(A2) * py_pow_int(t, a, 2.0) + P(A1) * a + P(A0);
}

/* RcamModel.coefficients at zero surfaces (u = Surfaces(0, 0, 0, 0), kept as operations) */
static void coefficients0(Tick *t, const Condition *c, double *cl, double *cd, double *cy,
                          double *c_roll, double *c_pitch, double *c_yaw) {
    const double ue = 0.0, ua = 0.0, ur = 0.0;
    double a = c->alpha, b = c->beta, v = c->airspeed;
    double p = c->p, q = c->q, r = c->r;
    double eps = P(DEPS_DALPHA) * (a - P(ALPHA_L0_RAD));
    double alpha_t = a - eps + ue + py_div(t, 1.3 * q * P(LT_M), v);
    *cl = wing_body_lift(t, a) + 3.1 * (P(ST_M2) / P(S_M2)) * alpha_t;
    *cd = 0.13 + 0.07 * py_pow_int(t, 5.5 * a + 0.654, 2.0);
    *cy = -1.6 * b + 0.24 * ur;
    double k = py_div(t, P(CBAR_M), v);
    *c_roll = -1.4 * b + k * (-11.0 * p + 5.0 * r) - 0.6 * ua + 0.22 * ur;
    *c_pitch = -0.59 - 3.1 * P(TAIL_VOLUME) * (a - eps) + k * P(CMQ) * q
               - 3.1 * P(TAIL_VOLUME) * ue;
    *c_yaw = (1.0 - py_div(t, a * 180.0, 15.0 * M_PI)) * b + k * (1.7 * p - 11.5 * r)
             - 0.63 * ur;
}

typedef struct {
    double moment0, elevator, thrust_arm, damping;
} PitchTerms;

typedef struct {
    double l0, n0, l_a, l_r, n_a, n_r;
} LateralTerms;

/* RcamModel.moment_terms */
static void moment_terms(Tick *t, const Condition *c, PitchTerms *pt, LateralTerms *lt) {
    double a = c->alpha, v = c->airspeed;
    double dx = P(CG_DX), dy = P(CG_DY), dz = P(CG_DZ);
    double ca = M_COS(t, a), sa = M_SIN(t, a);
    double cl, cd, cy, c_roll, c_pitch, c_yaw;
    coefficients0(t, c, &cl, &cd, &cy, &c_roll, &c_pitch, &c_yaw);
    double qs = 0.5 * c->density * v * v * P(S_M2);
    double qsc = qs * P(CBAR_M);
    double drag = cd * qs, side = cy * qs, lift = cl * qs;
    double fx = -drag * ca + lift * sa, fy = side, fz = -drag * sa - lift * ca;
    double roll0 = c_roll * qsc + fy * dz - fz * dy;
    double pitch0 = c_pitch * qsc + fz * dx - fx * dz;
    double yaw0 = c_yaw * qsc + fx * dy - fy * dx;
    /* lift_pitch(dcl) = -dl * ca * dx - dl * sa * dz with dl = dcl * qs */
    double dl_e = P(TAIL_LIFT) * qs;
    double elevator = -3.1 * P(TAIL_VOLUME) * qsc + (-dl_e * ca * dx - dl_e * sa * dz);
    double dl_q = py_div(t, P(TAIL_LIFT) * 1.3 * P(LT_M), v) * qs;
    double damping =
        -(py_div(t, P(CBAR_M), v) * P(CMQ) * qsc + (-dl_q * ca * dx - dl_q * sa * dz));
    double dside = 0.24 * qs;
    pt->moment0 = pitch0;
    pt->elevator = elevator;
    pt->thrust_arm = P(THRUST_ARM_M);
    pt->damping = damping;
    lt->l0 = roll0;
    lt->n0 = yaw0;
    lt->l_a = -0.6 * qsc;
    lt->l_r = 0.22 * qsc + dside * dz;
    lt->n_a = 0.0;
    lt->n_r = -0.63 * qsc - dside * dx;
}

/* RcamModel.thrust_n */
static inline double thrust_n(Tick *t, double throttle) {
    return P(N_ENGINES) * throttle * P(MASS_KG) * P(THRUST_N_PER_KG_RAD);
}

/* RcamModel.throttle_for_thrust: T / (N_ENGINES * MASS_KG * THRUST_N_PER_KG_RAD) */
static inline double throttle_for_thrust(Tick *t, double thrust) {
    return py_div(t, thrust, P(THRUST_PER_THROTTLE_N));
}

/* RcamModel.drag_n: qbar_pa * S * (0.13 + 0.07 (5.5 a + 0.654)**2), qbar = 0.5 rho V**2 */
static double drag_n(Tick *t, const Condition *c) {
    double qbar = 0.5 * c->density * py_pow_int(t, c->airspeed, 2.0);
    return qbar * P(S_M2) * (0.13 + 0.07 * py_pow_int(t, 5.5 * c->alpha + 0.654, 2.0));
}

/* RcamModel.lift_slope_per_rad */
static double lift_slope(Tick *t, const Condition *c) {
    double a = c->alpha;
    double wb = a <= P(ALPHA_SWITCH_RAD)
                    ? P(N_LIFT)
                    : 3 * P(A3) * py_pow_int(t, a, 2.0) + 2 * P(A2) * a + P(A1);
    return wb + 3.1 * (P(ST_M2) / P(S_M2)) * (1.0 - P(DEPS_DALPHA));
}

/* ---- harness.control.disturbance.AccelerationObserver --------------------------------- */

/* observe(p, r, dt) for the observer whose state starts at index base (LAT_EST_P or
   PIT_EST_P: estimate p, estimate r, has last, p0, r0, ṗ asked, ṙ asked). */
static void observe(Tick *t, int base, double tau, double p, double r, double dt, double *dp_out,
                    double *dr_out) {
    double *o = t->s + base;
    if (tau <= 0.0) {
        *dp_out = o[0];
        *dr_out = o[1];
        return;
    }
    if (o[2] != 0.0 && dt > 0.0) {
        double dp = py_div(t, p - o[3], dt) - o[5];
        double dr = py_div(t, r - o[4], dt) - o[6];
        if (isfinite(dp) && isfinite(dr)) {
            double a = py_div(t, dt, tau + dt);
            double ep = o[0], er = o[1];
            o[0] = ep + a * (dp - ep);
            o[1] = er + a * (dr - er);
        }
    }
    *dp_out = o[0];
    *dr_out = o[1];
}

/* asked(p, r, ṗ, ṙ, saturated) */
static void asked(Tick *t, int base, double tau, double p, double r, double pd, double rd,
                  int saturated) {
    double *o = t->s + base;
    if (tau <= 0.0) return;
    if (saturated) {
        o[2] = 0.0;
        return;
    }
    o[2] = 1.0;
    o[3] = p;
    o[4] = r;
    o[5] = pd;
    o[6] = rd;
}

/* ---- harness.control.reserve ---------------------------------------------------------- */

/* protected_rate_radps */
static double protected_rate(double target, double rate_max, double margin) {
    if (margin < 0.0 || isinf(rate_max)) return target;
    double bound = py_max(rate_max - margin, 0.0);
    return py_max(-bound, py_min(bound, target));
}

/* ---- the tick -------------------------------------------------------------------------- */

typedef struct {
    double pitch, rate, accel;
} PitchRef;

/* EnergyController.pitch_reference */
static PitchRef pitch_reference(Tick *t, const Condition *c) {
    PitchRef out;
    if (!isnan(IN(R_PITCH))) {
        out.pitch = IN(R_PITCH);
        out.rate = IN(R_PITCH_RATE);
        out.accel = IN(R_PITCH_ACCEL);
        return out;
    }
    double gamma = isnan(IN(R_GAMMA)) ? 0.0 : IN(R_GAMMA);
    double gamma_rate = isnan(IN(R_GAMMA_RATE)) ? 0.0 : IN(R_GAMMA_RATE);
    double gamma_accel = isnan(IN(R_GAMMA_ACCEL)) ? 0.0 : IN(R_GAMMA_ACCEL);
    double cos_roll = py_max(M_COS(t, IN(R_ROLL)), 0.3);
    double v = IN(R_AIRSPEED);
    double qs = 0.5 * IN(M_DENSITY) * py_pow_int(t, v, 2.0) * P(WING_AREA_M2) * cos_roll;
    double mass = P(MASS_KG);
    double slope = lift_slope(t, c);
    double cl = py_div(t, mass * (P(G_MPS2) * M_COS(t, gamma) + v * gamma_rate), qs);
    double alpha = P(TRIM_ALPHA) + py_div(t, cl - P(CL_TRIM), slope);
    double alpha_rate = py_div(t, mass * v * gamma_accel, qs * slope);
    out.pitch = gamma + alpha * cos_roll;
    out.rate = gamma_rate + alpha_rate * cos_roll;
    out.accel = gamma_accel;
    return out;
}

typedef struct {
    double aileron, rudder, roll_accel, yaw_accel;
} Lateral;

/* harness.control.lateral.lateral_law */
static Lateral lateral_law(Tick *t, double pitch_accel_ref, const LateralTerms *lt, double d_p,
                           double d_r) {
    Lateral out;
    double phi = IN(M_ROLL), theta = IN(M_PITCH);
    double phi_d = t->roll_rate, theta_d = t->pitch_rate, psi_d = t->heading_rate;
    double p = IN(M_P), q = IN(M_Q), r = IN(M_R);
    double e_roll = phi - IN(R_ROLL);
    double e_heading = wrap_pi(IN(M_HEADING) - IN(R_HEADING));
    double accel_roll = IN(R_ROLL_ACCEL) - P(ROLL_KP) * e_roll
                        - P(ROLL_KD) * (phi_d - IN(R_ROLL_RATE));
    double accel_heading = IN(R_HEADING_ACCEL) - P(HEADING_KP) * e_heading
                           - P(HEADING_KD) * (psi_d - IN(R_HEADING_RATE));
    double sp = M_SIN(t, phi), cp = M_COS(t, phi);
    double st = M_SIN(t, theta), ct = M_COS(t, theta);
    double roll_accel = accel_roll - st * accel_heading - psi_d * theta_d * ct;
    double yaw_accel = cp * ct * accel_heading - pitch_accel_ref * sp - theta_d * phi_d * cp
                       - psi_d * phi_d * sp * ct - psi_d * theta_d * cp * st;
    double ix = P(IX), iy = P(IY), iz = P(IZ), ixz = P(IXZ);
    double ask_roll = roll_accel - d_p;
    double ask_yaw = yaw_accel - d_r;
    double rhs_roll =
        ix * ask_roll - ixz * ask_yaw + (iz - iy) * q * r - ixz * p * q - lt->l0;
    double rhs_yaw = iz * ask_yaw - ixz * ask_roll + (iy - ix) * p * q + ixz * q * r - lt->n0;
    double det = lt->l_a * lt->n_r - lt->l_r * lt->n_a;
    out.aileron = py_div(t, rhs_roll * lt->n_r - lt->l_r * rhs_yaw, det);
    out.rudder = py_div(t, lt->l_a * rhs_yaw - lt->n_a * rhs_roll, det);
    out.roll_accel = roll_accel;
    out.yaw_accel = yaw_accel;
    return out;
}

/* Measurement.steady_air_sin_gamma */
static double steady_air_sin_gamma(Tick *t) {
    double v = IN(M_AIRSPEED);
    if (IN(M_AIR_MOVING) == 0.0) {
        double gamma = M_ASIN(t, py_max(-1.0, py_min(1.0, py_div(t, IN(M_CLIMB_RATE), v))));
        return M_SIN(t, gamma);
    }
    return py_max(-1.0, py_min(1.0, py_div(t, IN(M_CLIMB_RATE) - IN(M_STEADY_UP), v)));
}

/* LongitudinalLoops.throttle: returns the throttle (model unit) */
static double loops_throttle(Tick *t, const Condition *c, const PitchRef *pitch,
                             int has_altitude) {
    int air_moving = IN(M_AIR_MOVING) != 0.0;
    double dt = IN(DT);
    double e_v = IN(M_AIRSPEED) - IN(M_GUST_AIRSPEED) - IN(R_AIRSPEED);
    double pitch_rate = t->pitch_rate;
    Condition steady = *c;
    if (air_moving) {
        steady.airspeed = IN(M_AIRSPEED) - IN(M_GUST_AIRSPEED);
        steady.alpha = IN(M_ALPHA) - IN(M_GUST_ALPHA);
    }
    double load = py_div(t, drag_n(t, &steady), P(MASS_KG)) + P(G_MPS2) * steady_air_sin_gamma(t);
    if (P(GUST_THRUST_FILTER_TAU) > 0.0 && air_moving) {
        double prev = S(LOAD_FILTERED_SET) != 0.0 ? S(LOAD_FILTERED) : load;
        load = prev + py_div(t, dt, P(GUST_THRUST_FILTER_TAU) + dt) * (load - prev);
        S(LOAD_FILTERED) = load;
        S(LOAD_FILTERED_SET) = 1.0;
    }
    double accel = load + IN(R_AIRSPEED_RATE)
                   - (air_moving ? P(GUST_SPEED_KDS) : P(SPEED_KDS)) * e_v
                   - P(SPEED_KI) * S(SPEED_INTEGRAL);
    accel = accel + (-P(THROTTLE_PITCH) * (IN(M_PITCH) - pitch->pitch)
                     - (P(THROTTLE_PITCH_RATE) * (pitch_rate - pitch->rate)));
    double alt_term = 0.0;
    if (has_altitude) {
        alt_term = P(ALT_K4) * (IN(M_ALTITUDE) - IN(R_ALTITUDE));
        accel = accel + alt_term;
    }
    if (P(THRUST_FILTER_TAU) > 0.0) {
        double prev = S(ACCEL_FILTERED_SET) != 0.0 ? S(ACCEL_FILTERED) : accel;
        accel = prev + py_div(t, dt, P(THRUST_FILTER_TAU) + dt) * (accel - prev);
        S(ACCEL_FILTERED) = accel;
        S(ACCEL_FILTERED_SET) = 1.0;
    }
    double cos_alpha = py_max(M_COS(t, IN(M_ALPHA)), 0.2);
    double thrust = py_div(t, P(MASS_KG) * accel, cos_alpha);
    double throttle = throttle_for_thrust(t, thrust);
    double lo = P(THROTTLE_LO), hi = P(THROTTLE_HI);
    S(RESERVE_SURPLUS) = 0.0;
    double idle_band = 0.0, full_band = 0.0;
    double f_idle = P(IDLE_RESERVE), f_full = P(FULL_RESERVE);
    if (has_altitude && py_max(f_idle, f_full) > 0.0) {
        double k = py_div(t, cos_alpha, P(MASS_KG));
        idle_band = f_idle * (hi - lo);
        full_band = f_full * (hi - lo);
        double base = accel - alt_term;
        if (idle_band > 0.0 && alt_term < 0.0) {
            double edge = thrust_n(t, lo + idle_band) * k;
            if (accel < edge) accel = base + py_min(0.0, py_max(alt_term, edge - base));
        }
        if (full_band > 0.0 && alt_term > 0.0) {
            double edge = thrust_n(t, hi - full_band) * k;
            if (accel > edge) accel = base + py_max(0.0, py_min(alt_term, edge - base));
        }
        thrust = py_div(t, P(MASS_KG) * accel, cos_alpha);
        throttle = throttle_for_thrust(t, thrust);
        /* reserve_surplus_mps2, its bands recomputed from the stops as it does */
        double ib = f_idle * (hi - lo), fb = f_full * (hi - lo);
        double surplus = 0.0;
        if (ib > 0.0 && throttle < lo + ib)
            surplus = thrust_n(t, lo + ib) * k - accel;
        else if (fb > 0.0 && throttle > hi - fb)
            surplus = thrust_n(t, hi - fb) * k - accel;
        S(RESERVE_SURPLUS) = surplus;
    }
    lo = lo + idle_band;
    hi = hi - full_band;
    if ((lo < throttle && throttle < hi) || (throttle >= hi && e_v > 0)
        || (throttle <= lo && e_v < 0))
        S(SPEED_INTEGRAL) = S(SPEED_INTEGRAL) + e_v * dt;
    return throttle;
}

/* LongitudinalLoops._protect */
static double protect(Tick *t, const PitchRef *pitch, double e, double c, double cp, double iy,
                      const PitchTerms *terms) {
    double target = pitch->rate - P(PITCH_ZETA) * (e + c);
    double held = protected_rate(target, P(PITCH_RATE_MAX), P(PITCH_RATE_MARGIN));
    if (held == target) return 0.0;
    return py_div(t, py_div(t, iy * P(PITCH_KD) * (held - target), cp), terms->elevator);
}

/* LongitudinalLoops.elevator */
static double loops_elevator(Tick *t, const PitchRef *pitch, int has_altitude, double throttle,
                             double yaw_accel, const PitchTerms *terms) {
    double dt = IN(DT);
    double roll_rate = t->roll_rate, pitch_rate = t->pitch_rate;
    double p = IN(M_P), q = IN(M_Q), r = IN(M_R);
    double kd = P(PITCH_KD), zeta = P(PITCH_ZETA);
    double e = IN(M_PITCH) - pitch->pitch, e_rate = pitch_rate - pitch->rate;
    double theta_acc = pitch->accel - (zeta + kd) * e_rate - kd * zeta * e;
    if (P(PITCH_KI) > 0.0 && !has_altitude) {
        S(PITCH_INTEGRAL) = S(PITCH_INTEGRAL) + e * dt;
        double bound = py_div(t, P(PITCH_INTEGRAL_MAX), P(PITCH_KI));
        S(PITCH_INTEGRAL) = py_max(-bound, py_min(bound, S(PITCH_INTEGRAL)));
        theta_acc = theta_acc - P(PITCH_KI) * S(PITCH_INTEGRAL);
    }
    double sp = M_SIN(t, IN(M_ROLL)), cp = py_max(M_COS(t, IN(M_ROLL)), 0.2);
    double q_dot =
        py_div(t, theta_acc + yaw_accel * sp + (q * sp + r * M_COS(t, IN(M_ROLL))) * roll_rate,
               cp);
    double ix = P(IX), iy = P(IY), iz = P(IZ), ixz = P(IXZ);
    double d_q, d_unused;
    observe(t, S_PIT_EST_P, P(PITCH_OBSERVER_TAU), q, 0.0, dt, &d_q, &d_unused);
    q_dot = q_dot - d_q;
    double moment = iy * q_dot + (ix - iz) * p * r + ixz * (p * p - r * r);
    double thrust_moment = terms->thrust_arm * thrust_n(t, throttle);
    double elevator = py_div(t, moment - terms->moment0 - thrust_moment, terms->elevator);
    double lo = P(ELEVATOR_MIN), hi = P(ELEVATOR_MAX);
    if (!has_altitude) {
        elevator = elevator + protect(t, pitch, e, 0.0, cp, iy, terms);
        asked(t, S_PIT_EST_P, P(PITCH_OBSERVER_TAU), q, 0.0, q_dot, 0.0,
              !(lo < elevator && elevator < hi));
        return elevator;
    }
    double e_z = IN(M_ALTITUDE) - IN(R_ALTITUDE);
    double e_zdot = IN(M_CLIMB_RATE) - IN(R_ALTITUDE_RATE);
    double s = P(ALT_INTEGRAL_SCALE);
    double pitch_cmd = P(ALT_K1) * e_z + P(ALT_K2) * tanh(s * S(ALTITUDE_INTEGRAL))
                       + P(ALT_K3) * e_zdot;
    pitch_cmd = pitch_cmd - py_div(t, P(RESERVE_PITCH_GAIN) * S(RESERVE_SURPLUS), P(G_MPS2));
    double scale = py_div(t, -iy * kd * zeta, terms->elevator);
    elevator = elevator + scale * pitch_cmd;
    elevator = elevator + protect(t, pitch, e, pitch_cmd, cp, iy, terms);
    asked(t, S_PIT_EST_P, P(PITCH_OBSERVER_TAU), q,
          0.0, q_dot + py_div(t, scale * pitch_cmd * terms->elevator, iy), 0.0,
          !(lo < elevator && elevator < hi));
    int pushes_up = scale * e_z > 0.0;
    if ((lo < elevator && elevator < hi) || (elevator >= hi && !pushes_up)
        || (elevator <= lo && pushes_up))
        S(ALTITUDE_INTEGRAL) = S(ALTITUDE_INTEGRAL) + e_z * dt;
    double limit = s > 0 ? py_div(t, P(TANH_ARG_MAX), s) : INFINITY;
    S(ALTITUDE_INTEGRAL) = py_max(-limit, py_min(limit, S(ALTITUDE_INTEGRAL)));
    return elevator;
}

/* controller._clip */
static inline double clip(double x, double lo, double hi) {
    x = x > lo ? x : lo;
    return x < hi ? x : hi;
}

/* Measurement.__post_init__: the Euler rates from the body rates */
static void euler_rates(Tick *t) {
    double p = IN(M_P), q = IN(M_Q), r = IN(M_R);
    double sp = M_SIN(t, IN(M_ROLL)), cp = M_COS(t, IN(M_ROLL));
    double ct = py_max(M_COS(t, IN(M_PITCH)), 1e-3);
    double tt = M_TAN(t, IN(M_PITCH));
    t->roll_rate = p + (q * sp + r * cp) * tt;
    t->pitch_rate = q * cp - r * sp;
    t->heading_rate = py_div(t, q * sp + r * cp, ct);
}

/* EnergyController.update */
static void update(Tick *t, double *out) {
    euler_rates(t);
    Condition c = {IN(M_AIRSPEED), IN(M_ALPHA), IN(M_BETA), IN(M_P),
                   IN(M_Q),        IN(M_R),     IN(M_DENSITY)};
    double dt = IN(DT);
    PitchRef pitch = pitch_reference(t, &c);
    int has_altitude = !isnan(IN(R_ALTITUDE));
    PitchTerms pt;
    LateralTerms lt;
    moment_terms(t, &c, &pt, &lt);
    double p = IN(M_P), r = IN(M_R);
    double d_p, d_r;
    observe(t, S_LAT_EST_P, P(LATERAL_OBSERVER_TAU), p, r, dt, &d_p, &d_r);
    Lateral lat = lateral_law(t, pitch.accel, &lt, d_p, d_r);
    double lon_throttle = loops_throttle(t, &c, &pitch, has_altitude);
    double throttle = clip(lon_throttle, P(THROTTLE_LO), P(THROTTLE_HI));
    double elevator = loops_elevator(t, &pitch, has_altitude, throttle, lat.yaw_accel, &pt);
    double s_elevator = clip(elevator, P(ELEVATOR_MIN), P(ELEVATOR_MAX));
    double s_aileron = clip(lat.aileron, -P(AILERON_MAX), P(AILERON_MAX));
    double s_rudder = clip(lat.rudder, -P(RUDDER_MAX), P(RUDDER_MAX));
    asked(t, S_LAT_EST_P, P(LATERAL_OBSERVER_TAU), p, r, lat.roll_accel - d_p,
          lat.yaw_accel - d_r, s_aileron != lat.aileron || s_rudder != lat.rudder);
    S(LAST_ELEVATOR) = s_elevator;
    out[O_ELEVATOR] = s_elevator;
    out[O_AILERON] = s_aileron;
    out[O_RUDDER] = s_rudder;
    out[O_THROTTLE] = throttle;
    out[O_DEMAND_ELEVATOR] = elevator;
    out[O_DEMAND_AILERON] = lat.aileron;
    out[O_DEMAND_RUDDER] = lat.rudder;
    out[O_DEMAND_THROTTLE] = lon_throttle;
    out[O_PITCH_REF] = pitch.pitch;
    out[O_PITCH_REF_RATE] = pitch.rate;
    out[O_PITCH_REF_ACCEL] = pitch.accel;
}

/* ---- the module ----------------------------------------------------------------------- */

/* (cls, fields) of a harness.values.compiled_layout */
static int layout_of(PyObject *layouts, Py_ssize_t k, PyObject **cls, PyObject **fields) {
    PyObject *l = PyTuple_GET_ITEM(layouts, k);
    if (!PyTuple_Check(l) || PyTuple_GET_SIZE(l) != 2) {
        PyErr_SetString(PyExc_TypeError, "step(): layout: (class, fields) for each output");
        return -1;
    }
    *cls = PyTuple_GET_ITEM(l, 0);
    *fields = PyTuple_GET_ITEM(l, 1);
    return 0;
}

/* The ControlOutput of the outputs: ControlOutput(Surfaces(clipped), Surfaces(demand),
   PitchReference(...)), each made as its dataclass's __init__ makes it. */
static PyObject *control_output(PyObject *layouts, const double *out) {
    PyObject *oc, *of, *sc, *sf, *pc, *pf;
    if (layout_of(layouts, 0, &oc, &of) < 0 || layout_of(layouts, 1, &sc, &sf) < 0
        || layout_of(layouts, 2, &pc, &pf) < 0)
        return NULL;
    PyObject *parts[3];
    for (int k = 0; k < 2; k++) {
        PyObject *v[4];
        for (int i = 0; i < 4; i++) v[i] = PyFloat_FromDouble(out[4 * k + i]);
        parts[k] = new_instance(sc, sf, v, 4);
    }
    PyObject *v[3] = {PyFloat_FromDouble(out[O_PITCH_REF]),
                      PyFloat_FromDouble(out[O_PITCH_REF_RATE]),
                      PyFloat_FromDouble(out[O_PITCH_REF_ACCEL])};
    parts[2] = new_instance(pc, pf, v, 3);
    return new_instance(oc, of, parts, 3);
}

static PyObject *step(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 2 + N_INPUTS && nargs != 3 + N_INPUTS) {
        PyErr_Format(PyExc_TypeError, "step() takes %d or %d arguments (%zd given)",
                     2 + N_INPUTS, 3 + N_INPUTS, nargs);
        return NULL;
    }
    PyObject *layouts = nargs == 3 + N_INPUTS ? args[2 + N_INPUTS] : NULL;
    if (layouts != NULL && (!PyTuple_Check(layouts) || PyTuple_GET_SIZE(layouts) != 3)) {
        PyErr_SetString(PyExc_TypeError, "step(): layout: ControlOutput's, Surfaces', "
                                         "PitchReference's");
        return NULL;
    }
    double in[N_INPUTS];
    if (arg_doubles(args + 2, N_INPUTS, in) < 0) return NULL;
    Py_buffer params, state;
    if (double_buffer(args[0], &params, N_PARAMS, 0, "params") < 0) return NULL;
    if (double_buffer(args[1], &state, N_STATE, 1, "state") < 0) {
        PyBuffer_Release(&params);
        return NULL;
    }
    Tick t = {(const double *)params.buf, (double *)state.buf, in, OK, 0.0, 0.0, 0.0};
    double out[N_OUTPUTS];
    update(&t, out);
    PyBuffer_Release(&params);
    PyBuffer_Release(&state);
    switch (t.err) {
    case ERR_ZERO_DIVISION:
        PyErr_SetString(PyExc_ZeroDivisionError, "float division by zero");
        return NULL;
    case ERR_DOMAIN:
        PyErr_SetString(PyExc_ValueError, "math domain error");
        return NULL;
    case ERR_RANGE:
        PyErr_SetString(PyExc_OverflowError, "math range error");
        return NULL;
    }
    if (layouts != NULL) return control_output(layouts, out);
    PyObject *result = PyTuple_New(N_OUTPUTS);
    if (result == NULL) return NULL;
    for (int i = 0; i < N_OUTPUTS; i++) {
        PyObject *x = PyFloat_FromDouble(out[i]);
        if (x == NULL) {
            Py_DECREF(result);
            return NULL;
        }
        PyTuple_SET_ITEM(result, i, x);
    }
    return result;
}

static PyMethodDef methods[] = {
    {"step", (PyCFunction)(void (*)(void))step, METH_FASTCALL,
     "step(params, state, *inputs) -> outputs: one control tick of the energy controller."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_energy_step",
                                    "The energy controller's tick, compiled (RCAM).", -1,
                                    methods};

PyMODINIT_FUNC PyInit__energy_step(void) {
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    const char *keys[] = {"PARAM_NAMES", "STATE_NAMES", "INPUT_NAMES", "OUTPUT_NAMES"};
    PyObject *values[] = {name_tuple(param_names, N_PARAMS), name_tuple(state_names, N_STATE),
                          name_tuple(input_names, N_INPUTS), name_tuple(output_names, N_OUTPUTS)};
    if (add_constants(m, 4, keys, values) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
