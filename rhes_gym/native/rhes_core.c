/* The compiled core of rhes-gym: the RHES model, the RODAS4 fast solver and the env's control step in C.

   A line-by-line twin of the numba kernels it replaces at run time (``model.evaluate``, ``solvers.fast.advance``
   and ``interval``, ``road.hermite``, ``rewards.terms_kernel`` and ``combine_kernel``, ``engine.car_step`` and
   ``car_start``): the same operations in the same order, so that its results equal theirs to the bit
   (tests/test_native.py holds it to that over every action mode, road class and ending). The equations are
   Zheng & Gao 2019's, as cited in the Python twins, whose docstrings say the why; here each function names its
   twin. Why C: it is built once, at install, and loads at import speed, where numba compiled these kernels for
   about a minute in every fresh environment.

   Floating point: no fast-math and no contraction (``-ffp-contract=off``, set by setup.py), as numba compiles;
   ``ipow`` is numba's power by a constant integer (square-and-multiply), every other power is libm's ``pow``.
   Every index comes from constants.h, generated from the Python modules. The library is the Python module
   ``rhes_gym.native._core``, built by setup.py; its functions are at the end. */

#define PY_SSIZE_T_CLEAN
#include <Python.h> /* first, as Python asks; only the module's functions at the end use it */

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "constants.h"


#define NS M_N_STATE
#define NQ M_N_QUAD
#define NC F_NC
#define NB M__NB

/* numba's x ** n for a literal integer n >= 0 (numbers.static_power_impl): square and multiply from 1 */
static inline double ipow(double x, int n) {
    double r = 1.0;
    double a = x;
    while (n != 0) {
        if (n & 1) r = r * a;
        n >>= 1;
        a = a * a;
    }
    return r;
}

static inline double dmax(double a, double b) { return b > a ? b : a; } /* Python's max(a, b) */
static inline double dmin(double a, double b) { return b < a ? b : a; } /* Python's min(a, b) */

/* ------------------------------------------------------------------------------------------ road.hermite */
typedef struct {
    const double *knots, *z, *dz;
    int64_t n;
    double x_start, speed;
} road_t;

static int64_t searchsorted_left(const double *a, int64_t n, double v) {
    int64_t lo = 0, hi = n;
    while (lo < hi) {
        int64_t mid = (lo + hi) >> 1;
        if (a[mid] < v)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

static void hermite(double xq, const double *knots, const double *z, const double *dz, int64_t n, double *val,
                    double *d1, double *d2) {
    double x0 = knots[0];
    double step = (knots[n - 1] - x0) / (double)(n - 1);
    int64_t i = (int64_t)((xq - x0) / step);
    if (i < 0) i = 0;
    if (i > n - 2) i = n - 2;
    if (!(knots[i] <= xq && xq <= knots[i + 1])) {
        if (xq <= x0)
            i = 0;
        else if (xq >= knots[n - 1])
            i = n - 2;
        else {
            i = searchsorted_left(knots, n, xq) - 1;
            if (i < 0) i = 0;
            if (i > n - 2) i = n - 2;
        }
    }
    double h = knots[i + 1] - knots[i];
    double s = (xq - knots[i]) / h;
    double y0 = z[i], y1 = z[i + 1];
    double m0 = dz[i] * h, m1 = dz[i + 1] * h;
    double s2 = s * s;
    double s3 = s2 * s;
    *val = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * m1;
    *d1 = ((6 * s2 - 6 * s) * y0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * y1 + (3 * s2 - 2 * s) * m1) / h;
    *d2 = ((12 * s - 6) * y0 + (6 * s - 4) * m0 + (-12 * s + 6) * y1 + (6 * s - 2) * m1) / (h * h);
}

/* road.road_inputs: height [m], rate [m/s] and second rate [m/s^2] at time t */
static inline void road_inputs(double t, const road_t *rd, double *w, double *wd, double *wdd) {
    double v, d1, d2;
    hermite(rd->x_start + rd->speed * t, rd->knots, rd->z, rd->dz, rd->n, &v, &d1, &d2);
    *w = v;
    *wd = rd->speed * d1;
    *wdd = rd->speed * rd->speed * d2;
}

/* ------------------------------------------------------------------------- model: component laws (eqs. 8-25) */
typedef const double *par_t;

/* model._node_pressure: P [Pa], Boes' beta [Pa] (eq. 11), y = e^z and 1 / (K e^y) */
static inline void node_pressure(double z, par_t p, double *pr, double *beta, double *y, double *k) {
    double yy = exp(z);
    double em1 = expm1(yy);
    *pr = p[M_P_PREF] / 99.0 * em1;
    *beta = p[M_P_BREF] * yy / (2.0 * M__LN10);
    *y = yy;
    *k = 1.0 / (p[M_P_EOSK] * (em1 + 1.0));
}

static inline double eos_pressure(double z, par_t p) { return p[M_P_PREF] / 99.0 * expm1(exp(z)); }

/* model._orifice */
static inline void orifice(double dp, double k, double plam, double *q, double *dq) {
    double r = dp * dp + plam * plam;
    double r14 = 1.0 / sqrt(sqrt(r));
    *q = k * dp * r14;
    *dq = k * r14 * (1.0 - dp * dp / (2.0 * r));
}

/* model._stop_spring */
static inline void stop_spring(double pen, double k_bump, double k_end, double length, double *f, double *k) {
    if (pen <= 0.0) {
        *f = 0.0;
        *k = 0.0;
    } else if (pen <= length) {
        *f = k_bump * pen;
        *k = k_bump;
    } else {
        *f = k_bump * pen + k_end * (pen - length);
        *k = k_bump + k_end;
    }
}

/* model._accumulator: eqs. (12)-(14) */
static inline void accumulator(double vacf, par_t p, double *vgas, double *pac) {
    double vacf_p = vacf > 0.0 ? vacf : 0.0;
    *vgas = p[M_P_V0] - vacf_p;
    *pac = vacf_p > 0.0 ? p[M_P_PPC] * pow(p[M_P_V0] / *vgas, p[M_P_KAPPA]) : p[M_P_PPC];
}

/* model._tanh */
static inline double tanh_s(double a) {
    if (a > 20.0) return 1.0;
    if (a < -20.0) return -1.0;
    return tanh(a);
}

/* model._check_valve */
static inline void check_valve(double dp, double k, double plam, double psw, double *q_out, double *dq_out) {
    double a = dp / psw;
    if (a < -20.0) {
        *q_out = 0.0;
        *dq_out = 0.0;
        return;
    }
    double q, dq;
    orifice(dp, k, plam, &q, &dq);
    double th = tanh_s(a);
    double s = 0.5 * (1.0 + th);
    double ds = 0.5 * (1.0 - th * th) / psw;
    *q_out = q * s;
    *dq_out = dq * s + q * ds;
}

static inline double clip01(double a) { return a < 0.0 ? 0.0 : (a > 1.0 ? 1.0 : a); }

/* model.end_stop_penetrations */
static inline void end_stop_penetrations(double defl, par_t p, double *de, double *dc) {
    double e = defl - p[M_P_XEXT];
    *de = e > 0.0 ? e : 0.0;
    double c = p[M_P_XCOMP] - defl;
    *dc = c > 0.0 ? c : 0.0;
}

/* model.end_stop_penetration */
static inline double end_stop_penetration(double defl, par_t p) {
    double de, dc;
    end_stop_penetrations(defl, p, &de, &dc);
    return de > dc ? de : dc;
}

typedef struct { double f_es, dfes_dx, dfes_dxd, de, dc, cb; } stops_t;
typedef struct { double va, dva, vb, dvb; } vols_t;
typedef struct { double qa_in, dqa_in, qa_out, dqa_out, qb_in, dqb_in, qb_out, dqb_out; } valves_t;
typedef struct { double q_ac, dqac_dpm, dqac_dv, dqac_dav, dp_ac, dpac; } acc_t;
typedef struct {
    double q_m, dpmot, dqm_dpm, dqm_dom, ddp_dpm, ddp_dom, t_m, dtm_dpm, dtm_dom, ph, cf, thm, xsech, g, dg;
} motor_t;
typedef struct { double q_bp, h_bp, dh_bp, bp, dpr; } bypass_t;
typedef struct { double n_a, n_b, vm, n_m; } nodes_t;

/* model._end_stops */
static inline stops_t end_stops(double defl, double rate, par_t p) {
    stops_t s;
    double de, dc;
    end_stop_penetrations(defl, p, &de, &dc);
    double lb = p[M_P_LBUMP];
    double cb = p[M_P_CBUMP] / lb;
    double f_el_e, k_el_e, f_el_c, k_el_c;
    stop_spring(de, p[M_P_KBUMP], p[M_P_KEND], lb, &f_el_e, &k_el_e);
    stop_spring(dc, p[M_P_KBUMP], p[M_P_KEND], lb, &f_el_c, &k_el_c);
    s.f_es = f_el_e - f_el_c + cb * (de + dc) * rate;
    s.dfes_dx = k_el_e + k_el_c + cb * rate * ((de > 0.0 ? 1.0 : 0.0) - (dc > 0.0 ? 1.0 : 0.0));
    s.dfes_dxd = cb * (de + dc);
    s.de = de;
    s.dc = dc;
    s.cb = cb;
    return s;
}

/* model._chamber_volumes: eq. (5) plus the dead volume */
static inline vols_t chamber_volumes(double defl, par_t p) {
    vols_t v;
    double aa = p[M_P_AA], ab = p[M_P_AB];
    v.va = aa * (p[M_P_X0] - defl) + p[M_P_VDEAD];
    v.vb = ab * (p[M_P_XB0] + defl) + p[M_P_VDEAD];
    double floor_ = 0.1 * p[M_P_VDEAD];
    v.dva = -aa;
    v.dvb = ab;
    if (v.va < floor_) {
        v.va = floor_;
        v.dva = 0.0;
    }
    if (v.vb < floor_) {
        v.vb = floor_;
        v.dvb = 0.0;
    }
    return v;
}

/* model._valve_flows: eqs. (8), (9) */
static inline valves_t valve_flows(double pa, double pb, double pm, par_t p) {
    valves_t v;
    double kcv = p[M_P_KCV], plam = p[M_P_PLAM], psw = p[M_P_PSW], pr = p[M_P_PR];
    check_valve(pr - pa, kcv, plam, psw, &v.qa_in, &v.dqa_in);
    check_valve(pa - pm, kcv, plam, psw, &v.qa_out, &v.dqa_out);
    check_valve(pr - pb, kcv, plam, psw, &v.qb_in, &v.dqb_in);
    check_valve(pb - pm, kcv, plam, psw, &v.qb_out, &v.dqb_out);
    return v;
}

/* model._accumulator_port: eq. (15), regularised, and eq. (13) */
static inline acc_t accumulator_port(double pm, double vacf, double av, par_t p) {
    acc_t a;
    double psw = p[M_P_PSW];
    double vacf_p = vacf > 0.0 ? vacf : 0.0;
    double vgas, pac;
    accumulator(vacf, p, &vgas, &pac);
    double dpac = p[M_P_KAPPA] * pac / vgas;
    double dp_ac = pm - pac;
    double h_ac, dh_ac;
    orifice(dp_ac, p[M_P_KAC], p[M_P_PLAM], &h_ac, &dh_ac);
    double th = tanh_s(dp_ac / psw);
    double s_ac = 0.5 * (1.0 + th);
    double ds_ac = 0.5 * (1.0 - th * th) / psw;
    double ve = p[M_P_VEMPTY];
    double phi = vacf_p / (vacf_p + ve);
    double dphi = vacf > 0.0 ? ve / ((vacf_p + ve) * (vacf_p + ve)) : 0.0;
    double gate = s_ac + (1.0 - s_ac) * phi;
    a.q_ac = av * h_ac * gate;
    a.dqac_dpm = av * (dh_ac * gate + h_ac * ds_ac * (1.0 - phi));
    a.dqac_dv = -a.dqac_dpm * dpac + av * h_ac * (1.0 - s_ac) * dphi;
    a.dqac_dav = h_ac * gate;
    a.dp_ac = dp_ac;
    a.dpac = dpac;
    return a;
}

/* model._churchill: eq. (16) with Churchill's friction factor */
static inline void churchill(double q, par_t p, double *drop, double *slope) {
    double re = p[M_P_RE_Q] * fabs(q);
    double t1 = ipow(8.0 / re, 12);
    double lg = 2.457 * 0.9 * log(re / 7.0);
    double a = re > 7.0 ? ipow(lg, 16) : 0.0;
    double b = ipow(37530.0 / re, 16);
    double ab = a + b;
    double t2 = pow(ab, -1.5);
    double s = t1 + t2;
    double f = 8.0 * pow(s, 1.0 / 12.0);
    double da = re > 7.0 ? 16.0 * ipow(lg, 15) * 2.457 * 0.9 / re : 0.0;
    double ds = -12.0 * t1 / re - 1.5 * pow(ab, -2.5) * (da - 16.0 * b / re);
    double df = 8.0 / 12.0 * pow(s, 1.0 / 12.0 - 1.0) * ds;
    double phi = f * re / 64.0;
    double dphi = (df * re + f) / 64.0;
    *drop = p[M_P_RPL] * q * phi;
    *slope = p[M_P_RPL] * (phi + re * dphi);
}

/* model._motor_flow: eqs. (18), (23)-(25) as corrected */
static inline void motor_flow(double om, double dpr, par_t p, motor_t *m) {
    double dr = p[M_P_DR], klk = p[M_P_KLK], rpl = p[M_P_RPL];
    double kvol = p[M_P_KVOL];
    double den = 1.0 + klk * rpl;
    double q_m = (kvol * dr * om + klk * dpr) / den;
    if (p[M_P_PIPELAW] < 0.5 || p[M_P_RE_Q] * fabs(q_m) < M_RE_LAMINAR) {
        m->q_m = q_m;
        m->dpmot = dpr - rpl * q_m;
        m->dqm_dpm = klk / den;
        m->dqm_dom = kvol * dr / den;
        m->ddp_dpm = 1.0 / den;
        m->ddp_dom = -rpl * kvol * dr / den;
        m->g = rpl * q_m;
        m->dg = rpl;
        return;
    }
    double g, dg;
    for (int it = 0; it < 4; it++) {
        churchill(q_m, p, &g, &dg);
        q_m -= (q_m - kvol * dr * om - klk * (dpr - g)) / (1.0 + klk * dg);
    }
    churchill(q_m, p, &g, &dg);
    den = 1.0 + klk * dg;
    double dqm_dpm = klk / den, dqm_dom = kvol * dr / den;
    m->q_m = q_m;
    m->dpmot = dpr - g;
    m->dqm_dpm = dqm_dpm;
    m->dqm_dom = dqm_dom;
    m->ddp_dpm = 1.0 - dg * dqm_dpm;
    m->ddp_dom = -dg * dqm_dom;
    m->g = g;
    m->dg = dg;
}

/* model._motor: eqs. (18), (21)-(25) as corrected */
static inline motor_t motor(double pm, double om, par_t p) {
    motor_t m;
    double dr = p[M_P_DR];
    double dpr = pm - p[M_P_PR];
    motor_flow(om, dpr, p, &m);
    double dpmot = m.dpmot;
    double ph = dr * dpmot * om;
    double xm = ph / p[M_P_PMB];
    double thm = tanh_s(xm);
    double eta = p[M_P_ETAM];
    double cf = xm >= 0.0 ? (1.0 - eta) : (1.0 / eta - 1.0);
    m.t_m = dr * dpmot * (1.0 - cf * thm); /* eq. (21) */
    double sech2 = 1.0 - thm * thm;
    double dtm_ddp = dr * (1.0 - cf * thm) - dr * dpmot * cf * sech2 * dr * om / p[M_P_PMB];
    double dtm_dom_direct = -dr * dpmot * cf * sech2 * dr * dpmot / p[M_P_PMB];
    m.dtm_dpm = dtm_ddp * m.ddp_dpm;
    m.dtm_dom = dtm_ddp * m.ddp_dom + dtm_dom_direct;
    m.ph = ph;
    m.cf = cf;
    m.thm = thm;
    m.xsech = xm * sech2;
    return m;
}

/* model._bypass */
static inline bypass_t bypass_valve(double pm, double opening, par_t p) {
    bypass_t b;
    b.dpr = pm - p[M_P_PR];
    b.bp = clip01(opening);
    orifice(b.dpr, p[M_P_KBP], p[M_P_PLAM], &b.h_bp, &b.dh_bp);
    b.q_bp = b.bp * b.h_bp;
    return b;
}

/* model._node_balances: eqs. (10), (26), (27) */
static inline nodes_t node_balances(double rate, double vacf, const valves_t *v, const acc_t *a, const motor_t *m,
                                    const bypass_t *b, par_t p) {
    nodes_t n;
    n.n_a = v->qa_in - v->qa_out + p[M_P_AA] * rate;
    n.n_b = v->qb_in - v->qb_out - p[M_P_AB] * rate;
    n.vm = p[M_P_VPL] + (vacf > 0.0 ? vacf : 0.0);
    n.n_m = v->qa_out + v->qb_out - a->q_ac - m->q_m - b->q_bp;
    return n;
}

/* ------------------------------------------------------------------------------ model: the analytic Jacobian */
#define D(r, c) d[(r) * NB + (c)]
#define DQ(r, c) dq[(r) * NB + (c)]

/* model._jacobian_mechanics: eq. (3) */
static inline void jacobian_mechanics(double *d, par_t p, int passive, double kc, const stops_t *st) {
    double ms = p[M_P_MS], mus = p[M_P_MUS];
    double dfd_dxd = passive ? p[M_P_C] : 0.0;
    double dfd_dpa = passive ? 0.0 : p[M_P_AA];
    double dfd_dpb = passive ? 0.0 : -p[M_P_AB];
    D(M_V_S, M__B_X) = (-p[M_P_KS] - st->dfes_dx) / ms;
    D(M_V_S, M__B_XD) = (-dfd_dxd - st->dfes_dxd) / ms;
    D(M_V_S, M__B_PA) = -dfd_dpa / ms;
    D(M_V_S, M__B_PB) = -dfd_dpb / ms;
    D(M_V_US, M__B_X) = (p[M_P_KS] + st->dfes_dx) / mus;
    D(M_V_US, M__B_XD) = (dfd_dxd + st->dfes_dxd) / mus;
    D(M_V_US, M__B_XUS) = -kc / mus;
    D(M_V_US, M__B_PA) = dfd_dpa / mus;
    D(M_V_US, M__B_PB) = dfd_dpb / mus;
}

/* model._jacobian_nodes */
static inline double jacobian_nodes(double *d, par_t p, double rl, double vacf, const vols_t *vo, const valves_t *v,
                                    const acc_t *a, const motor_t *m, const bypass_t *b, const nodes_t *n) {
    double aa = p[M_P_AA], ab = p[M_P_AB], tauv = p[M_P_TAUV];
    double va = vo->va, dva = vo->dva, vb = vo->vb, dvb = vo->dvb;
    D(M_Z_A, M__B_PA) = (-v->dqa_in - v->dqa_out) / va;
    D(M_Z_A, M__B_PM) = v->dqa_out / va;
    D(M_Z_A, M__B_X) = -n->n_a * dva / (va * va);
    D(M_Z_A, M__B_XD) = aa / va;
    D(M_Z_B, M__B_PB) = (-v->dqb_in - v->dqb_out) / vb;
    D(M_Z_B, M__B_PM) = v->dqb_out / vb;
    D(M_Z_B, M__B_X) = -n->n_b * dvb / (vb * vb);
    D(M_Z_B, M__B_XD) = -ab / vb;
    double dnm_dpm = -v->dqa_out - v->dqb_out - a->dqac_dpm - m->dqm_dpm - b->bp * b->dh_bp;
    double vm = n->vm;
    D(M_Z_M, M__B_PA) = v->dqa_out / vm;
    D(M_Z_M, M__B_PB) = v->dqb_out / vm;
    D(M_Z_M, M__B_PM) = dnm_dpm / vm;
    D(M_Z_M, M__B_VACF) = -a->dqac_dv / vm - (vacf > 0.0 ? n->n_m / (vm * vm) : 0.0);
    D(M_Z_M, M__B_OM) = -m->dqm_dom / vm;
    D(M_Z_M, M__B_AV) = -a->dqac_dav / vm;
    D(M_Z_M, M__B_BP) = -b->h_bp / vm;
    D(M_V_ACF, M__B_PM) = a->dqac_dpm;
    D(M_V_ACF, M__B_VACF) = a->dqac_dv;
    D(M_V_ACF, M__B_AV) = a->dqac_dav;
    D(M_OMEGA, M__B_PM) = m->dtm_dpm / p[M_P_J];
    D(M_OMEGA, M__B_OM) = (m->dtm_dom - p[M_P_CVISC]) / p[M_P_J];
    D(M_OMEGA, M__B_I) = -p[M_P_KG] / p[M_P_J];
    if (rl < 1e300) {
        D(M_CURRENT, M__B_OM) = p[M_P_KG] / p[M_P_LIN];
        D(M_CURRENT, M__B_I) = -(p[M_P_RIN] + rl) / p[M_P_LIN];
    }
    D(M_VALVE, M__B_AV) = -1.0 / tauv;
    D(M_BYPASS, M__B_BP) = -1.0 / tauv;
    return dnm_dpm;
}

/* model._jacobian_power */
static inline void jacobian_power(double *dq, par_t p, double rl, double om, double cur, double pa, double pb,
                                  double pm, const valves_t *v, const acc_t *a, const motor_t *m, const bypass_t *b,
                                  const nodes_t *n, double dnm_dpm) {
    double aa = p[M_P_AA], ab = p[M_P_AB], pr = p[M_P_PR], dr = p[M_P_DR], klk = p[M_P_KLK], kvol = p[M_P_KVOL];
    if (rl < 1e300) DQ(M_E_REGEN, M__B_I) = 2.0 * cur * rl;
    DQ(M_E_COPPER, M__B_I) = 2.0 * cur * p[M_P_RIN];
    DQ(M_E_FRICTION, M__B_OM) = 2.0 * p[M_P_CVISC] * om;
    double dphi_dph = m->cf * (m->thm + m->xsech);
    DQ(M_E_MOTOR_MECH, M__B_PM) = dphi_dph * dr * om * m->ddp_dpm;
    DQ(M_E_MOTOR_MECH, M__B_OM) = dphi_dph * dr * (m->dpmot + om * m->ddp_dom);
    DQ(M_E_LEAKAGE, M__B_PM) = (2.0 * klk * m->dpmot + (kvol - 1.0) * dr * om) * m->ddp_dpm;
    DQ(M_E_LEAKAGE, M__B_OM) =
        (2.0 * klk * m->dpmot + (kvol - 1.0) * dr * om) * m->ddp_dom + (kvol - 1.0) * dr * m->dpmot;
    DQ(M_E_PIPE, M__B_PM) = (m->q_m * m->dg + m->g) * m->dqm_dpm;
    DQ(M_E_PIPE, M__B_OM) = (m->q_m * m->dg + m->g) * m->dqm_dom;
    DQ(M_E_CHECK_VALVES, M__B_PA) = -v->qa_in - (pr - pa) * v->dqa_in + v->qa_out + (pa - pm) * v->dqa_out;
    DQ(M_E_CHECK_VALVES, M__B_PB) = -v->qb_in - (pr - pb) * v->dqb_in + v->qb_out + (pb - pm) * v->dqb_out;
    DQ(M_E_CHECK_VALVES, M__B_PM) = -v->qa_out - (pa - pm) * v->dqa_out - v->qb_out - (pb - pm) * v->dqb_out;
    DQ(M_E_ACC_PORT, M__B_PM) = a->q_ac + a->dp_ac * a->dqac_dpm;
    DQ(M_E_ACC_PORT, M__B_VACF) = -a->dpac * a->q_ac + a->dp_ac * a->dqac_dv;
    DQ(M_E_ACC_PORT, M__B_AV) = a->dp_ac * a->dqac_dav;
    DQ(M_E_BYPASS, M__B_PM) = b->q_bp + b->dpr * b->bp * b->dh_bp;
    DQ(M_E_BYPASS, M__B_BP) = b->dpr * b->h_bp;
    DQ(M_E_COMPRESSIBILITY, M__B_PA) = n->n_a + (pa - pr) * (-v->dqa_in - v->dqa_out) + (pm - pr) * v->dqa_out;
    DQ(M_E_COMPRESSIBILITY, M__B_PB) = n->n_b + (pb - pr) * (-v->dqb_in - v->dqb_out) + (pm - pr) * v->dqb_out;
    DQ(M_E_COMPRESSIBILITY, M__B_PM) =
        (pa - pr) * v->dqa_out + (pb - pr) * v->dqb_out + n->n_m + (pm - pr) * dnm_dpm;
    DQ(M_E_COMPRESSIBILITY, M__B_XD) = (pa - pr) * aa - (pb - pr) * ab;
    DQ(M_E_COMPRESSIBILITY, M__B_VACF) = (pm - pr) * -a->dqac_dv;
    DQ(M_E_COMPRESSIBILITY, M__B_OM) = -(pm - pr) * m->dqm_dom;
    DQ(M_E_COMPRESSIBILITY, M__B_AV) = -(pm - pr) * a->dqac_dav;
    DQ(M_E_COMPRESSIBILITY, M__B_BP) = -(pm - pr) * b->h_bp;
}

/* model._map_row: the basis' partials onto the state */
static inline void map_row(const double *d, int r, double *out, double ba, double bb, double bm) {
    const double *dr = d + r * NB;
    double *o = out + r * NS;
    o[M_X_S] = dr[M__B_X];
    o[M_X_US] = -dr[M__B_X] + dr[M__B_XUS];
    o[M_V_S] = dr[M__B_XD];
    o[M_V_US] = -dr[M__B_XD];
    o[M_Z_A] = dr[M__B_PA] * ba;
    o[M_Z_B] = dr[M__B_PB] * bb;
    o[M_Z_M] = dr[M__B_PM] * bm;
    o[M_V_ACF] = dr[M__B_VACF];
    o[M_OMEGA] = dr[M__B_OM];
    o[M_CURRENT] = dr[M__B_I];
    o[M_VALVE] = dr[M__B_AV];
    o[M_BYPASS] = dr[M__B_BP];
}

typedef struct {
    double pa, ba, ya, pb, bb, yb, pm, bm, ym, ka, kb, km;
} fluid_t;

/* model._jacobian */
static void jacobian(double *wk, double *jac, double *jq, double *ft, double *qt, const double *f, const double *x,
                     const double *u, par_t p, const stops_t *st, double kc, double f_dyn, double acc_s,
                     const fluid_t *fl, const vols_t *vo, const valves_t *v, const acc_t *a, const motor_t *m,
                     const bypass_t *b, const nodes_t *n) {
    int passive = p[M_P_PASSIVE] > 0.5;
    double rate = x[M_V_S] - x[M_V_US], wd = u[M_U_WD], wdd = u[M_U_WDD], rl = u[M_U_RL];
    double de = st->de, dc = st->dc, cb = st->cb;
    memset(wk, 0, sizeof(double) * (NS + M_N_POWER) * NB);
    double *d = wk;
    double *dq = wk + NS * NB;
    jacobian_mechanics(d, p, passive, kc, st);
    if (passive) {
        DQ(M_E_PASSIVE, M__B_XD) = 2.0 * p[M_P_C] * rate;
    } else {
        double dnm_dpm = jacobian_nodes(d, p, rl, x[M_V_ACF], vo, v, a, m, b, n);
        jacobian_power(dq, p, rl, x[M_OMEGA], x[M_CURRENT], fl->pa, fl->pb, fl->pm, v, a, m, b, n, dnm_dpm);
    }
    DQ(M_E_ROAD, M__B_XUS) = -kc * wd;
    DQ(M_E_BUMP, M__B_X) = cb * ((de > 0.0 ? 1.0 : 0.0) - (dc > 0.0 ? 1.0 : 0.0)) * rate * rate;
    DQ(M_E_BUMP, M__B_XD) = 2.0 * cb * (de + dc) * rate;
    double sa = fl->ba / fl->ka, sb = fl->bb / fl->kb, sm = fl->bm / fl->km;
    for (int r = 0; r < NS; r++) map_row(d, r, jac, sa, sb, sm);
    if (!passive) {
        for (int j = 0; j < NS; j++) {
            jac[M_Z_A * NS + j] *= fl->ka;
            jac[M_Z_B * NS + j] *= fl->kb;
            jac[M_Z_M * NS + j] *= fl->km;
        }
        jac[M_Z_A * NS + M_Z_A] -= f[M_Z_A] * fl->ya;
        jac[M_Z_B * NS + M_Z_B] -= f[M_Z_B] * fl->yb;
        jac[M_Z_M * NS + M_Z_M] -= f[M_Z_M] * fl->ym;
    }
    jac[M_X_S * NS + M_V_S] = 1.0;
    jac[M_X_US * NS + M_V_US] = 1.0;
    for (int r = 0; r < M_N_POWER; r++) map_row(dq, r, jq, sa, sb, sm);
    for (int j = 0; j < NS; j++) {
        jq[M_Q_ACC2 * NS + j] = 2.0 * acc_s * jac[M_V_S * NS + j];
        jq[M_Q_TYRE2 * NS + j] = 0.0;
    }
    jq[M_Q_TYRE2 * NS + M_X_US] = -2.0 * f_dyn * kc;
    for (int i = 0; i < NS; i++) ft[i] = 0.0;
    for (int i = 0; i < NQ; i++) qt[i] = 0.0;
    ft[M_V_US] = kc * wd / p[M_P_MUS];
    qt[M_E_ROAD] = kc * wd * wd + f_dyn * wdd;
    qt[M_Q_TYRE2] = 2.0 * f_dyn * kc * wd;
}

/* model.evaluate: derivatives f, the quadrature integrands pw and, with want_jac, their Jacobians; returns the
   body acceleration [m/s^2], with the damping force [N] and the deepest end-stop penetration [m] */
static double evaluate(const double *x, const double *u, par_t p, double *f, double *pw, int want_jac, double *jac,
                       double *jq, double *ft, double *qt, double *wk, double *force, double *pen) {
    int passive = p[M_P_PASSIVE] > 0.5;
    double defl = x[M_X_S] - x[M_X_US]; /* eq. (4) */
    double rate = x[M_V_S] - x[M_V_US];
    double rl = u[M_U_RL];
    int open_circuit = !(rl < 1e300);
    double om = x[M_OMEGA], cur = x[M_CURRENT], vacf = x[M_V_ACF];
    double dt = p[M_P_DT0] + u[M_U_W] - x[M_X_US];
    double f_tyre = dt > 0.0 ? p[M_P_KT] * dt : 0.0;
    double kc = dt > 0.0 ? p[M_P_KT] : 0.0;
    stops_t st = end_stops(defl, rate, p);
    fluid_t fl;
    node_pressure(x[M_Z_A], p, &fl.pa, &fl.ba, &fl.ya, &fl.ka);
    node_pressure(x[M_Z_B], p, &fl.pb, &fl.bb, &fl.yb, &fl.kb);
    node_pressure(x[M_Z_M], p, &fl.pm, &fl.bm, &fl.ym, &fl.km);
    double pa = fl.pa, pb = fl.pb, pm = fl.pm;
    double f_d = passive ? p[M_P_C] * rate : pa * p[M_P_AA] - pb * p[M_P_AB] - p[M_P_FH0];
    double acc_s = (-p[M_P_KS] * defl - f_d - st.f_es) / p[M_P_MS];                          /* eq. (3) */
    double acc_us = (p[M_P_KS] * defl + f_d + st.f_es + f_tyre - p[M_P_MG]) / p[M_P_MUS]; /* eq. (3) */
    f[M_X_S] = x[M_V_S];
    f[M_V_S] = acc_s;
    f[M_X_US] = x[M_V_US];
    f[M_V_US] = acc_us;
    for (int i = 0; i < NQ; i++) pw[i] = 0.0;
    vols_t vo = chamber_volumes(defl, p);
    valves_t v = valve_flows(pa, pb, pm, p);
    acc_t a = accumulator_port(pm, vacf, clip01(x[M_VALVE]), p);
    motor_t m = motor(pm, om, p);
    bypass_t b = bypass_valve(pm, x[M_BYPASS], p);
    nodes_t n = node_balances(rate, vacf, &v, &a, &m, &b, p);
    if (passive) {
        for (int i = M_Z_A; i < NS; i++) f[i] = 0.0;
        pw[M_E_PASSIVE] = p[M_P_C] * rate * rate;
    } else {
        f[M_Z_A] = fl.ka * n.n_a / vo.va;
        f[M_Z_B] = fl.kb * n.n_b / vo.vb;
        f[M_Z_M] = fl.km * n.n_m / n.vm;
        f[M_V_ACF] = a.q_ac;                                                                 /* eq. (13) */
        f[M_OMEGA] = (m.t_m - p[M_P_CVISC] * om - p[M_P_KG] * cur) / p[M_P_J];               /* eqs. (19), (20), (29) */
        f[M_CURRENT] = open_circuit ? 0.0 : (p[M_P_KG] * om - cur * (p[M_P_RIN] + rl)) / p[M_P_LIN]; /* (30), (31) */
        f[M_VALVE] = (u[M_U_VALVE] - x[M_VALVE]) / p[M_P_TAUV];
        f[M_BYPASS] = (u[M_U_BYPASS] - x[M_BYPASS]) / p[M_P_TAUV];
        double dr = p[M_P_DR], klk = p[M_P_KLK], kvol = p[M_P_KVOL], pr = p[M_P_PR];
        pw[M_E_REGEN] = cur * cur * (open_circuit ? 0.0 : rl); /* eq. (33) */
        pw[M_E_COPPER] = cur * cur * p[M_P_RIN];
        pw[M_E_FRICTION] = p[M_P_CVISC] * om * om;
        pw[M_E_MOTOR_MECH] = m.ph * m.cf * m.thm;
        pw[M_E_LEAKAGE] = klk * m.dpmot * m.dpmot + (kvol - 1.0) * dr * om * m.dpmot;
        pw[M_E_PIPE] = m.g * m.q_m;
        pw[M_E_CHECK_VALVES] = (pr - pa) * v.qa_in + (pa - pm) * v.qa_out + (pr - pb) * v.qb_in + (pb - pm) * v.qb_out;
        pw[M_E_ACC_PORT] = a.dp_ac * a.q_ac;
        pw[M_E_BYPASS] = b.dpr * b.q_bp;
        pw[M_E_COMPRESSIBILITY] = (pa - pr) * n.n_a + (pb - pr) * n.n_b + (pm - pr) * n.n_m;
    }
    double f_dyn = f_tyre - p[M_P_MG];
    pw[M_Q_ACC2] = acc_s * acc_s;
    pw[M_Q_TYRE2] = f_dyn * f_dyn;
    pw[M_E_ROAD] = (f_tyre - p[M_P_MG]) * u[M_U_WD];
    pw[M_E_BUMP] = st.cb * (st.de + st.dc) * rate * rate;
    if (want_jac) jacobian(wk, jac, jq, ft, qt, f, x, u, p, &st, kc, f_dyn, acc_s, &fl, &vo, &v, &a, &m, &b, &n);
    *force = f_d;
    *pen = st.de > st.dc ? st.de : st.dc;
    return acc_s;
}

/* model.outputs */
static void outputs(const double *x, const double *u, par_t p, double *out) {
    double f[NS], pw[NQ], force, pen;
    double acc = evaluate(x, u, p, f, pw, 0, NULL, NULL, f, pw, NULL, &force, &pen);
    out[M_O_ACC] = acc;
    out[M_O_FORCE] = force;
    out[M_O_PEN] = pen;
    out[M_O_PA] = eos_pressure(x[M_Z_A], p);
    out[M_O_PB] = eos_pressure(x[M_Z_B], p);
    out[M_O_PM] = eos_pressure(x[M_Z_M], p);
    double vgas, pac;
    accumulator(x[M_V_ACF], p, &vgas, &pac);
    out[M_O_PAC] = pac;
    double dt = p[M_P_DT0] + u[M_U_W] - x[M_X_US];
    out[M_O_TYRE] = (dt > 0.0 ? p[M_P_KT] * dt : 0.0) - p[M_P_MG];
    out[M_O_TRAVEL] = x[M_X_S] - x[M_X_US];
    out[M_O_POWER] = pw[M_E_REGEN];
}

/* model.stored_energy */
static void stored_energy(const double *x, double w, par_t p, double *out) {
    double defl = x[M_X_S] - x[M_X_US];
    out[M_S_KE_BODY] = 0.5 * p[M_P_MS] * ipow(x[M_V_S], 2);
    out[M_S_KE_WHEEL] = 0.5 * p[M_P_MUS] * ipow(x[M_V_US], 2);
    out[M_S_SPRING] = 0.5 * p[M_P_KS] * defl * defl;
    double dt = p[M_P_DT0] + w - x[M_X_US];
    double d0 = p[M_P_DT0];
    out[M_S_TYRE] = (dt > 0.0 ? 0.5 * p[M_P_KT] * dt * dt : 0.0) - 0.5 * p[M_P_KT] * d0 * d0 + p[M_P_MG] * (x[M_X_US] - w);
    double de, dc;
    end_stop_penetrations(defl, p, &de, &dc);
    double lb = p[M_P_LBUMP];
    double me = de > lb ? de - lb : 0.0;
    double mc = dc > lb ? dc - lb : 0.0;
    out[M_S_BUMP] = 0.5 * p[M_P_KBUMP] * (de * de + dc * dc) + 0.5 * p[M_P_KEND] * (me * me + mc * mc);
    double vacf = x[M_V_ACF];
    double vgas, pac;
    accumulator(vacf, p, &vgas, &pac);
    if (vacf > 0.0)
        out[M_S_GAS] = (pac * vgas - p[M_P_PPC] * p[M_P_V0]) / (p[M_P_KAPPA] - 1.0) - p[M_P_PR] * vacf;
    else
        out[M_S_GAS] = (p[M_P_PPC] - p[M_P_PR]) * vacf;
    out[M_S_SHAFT] = 0.5 * p[M_P_J] * ipow(x[M_OMEGA], 2);
    out[M_S_INDUCTOR] = 0.5 * p[M_P_LIN] * ipow(x[M_CURRENT], 2);
}

/* ------------------------------------------------------------------------------------ the fast solver (RODAS4) */
/* fast._lu: LU with partial pivoting of the NC x NC matrix a, in place */
static int lu(double *a, int64_t *piv) {
    const int n = NC;
    for (int k = 0; k < n; k++) {
        int m = k;
        double big = fabs(a[k * n + k]);
        for (int i = k + 1; i < n; i++) {
            if (fabs(a[i * n + k]) > big) {
                big = fabs(a[i * n + k]);
                m = i;
            }
        }
        piv[k] = m;
        if (big == 0.0) return 0;
        if (m != k) {
            for (int j = 0; j < n; j++) {
                double tmp = a[k * n + j];
                a[k * n + j] = a[m * n + j];
                a[m * n + j] = tmp;
            }
        }
        double inv = 1.0 / a[k * n + k];
        for (int i = k + 1; i < n; i++) {
            a[i * n + k] *= inv;
            double lik = a[i * n + k];
            if (lik != 0.0)
                for (int j = k + 1; j < n; j++) a[i * n + j] -= lik * a[k * n + j];
        }
    }
    return 1;
}

/* fast._lu_solve */
static inline void lu_solve(const double *a, const int64_t *piv, double *b) {
    const int n = NC;
    for (int k = 0; k < n; k++) {
        int64_t m = piv[k];
        if (m != k) {
            double tmp = b[k];
            b[k] = b[m];
            b[m] = tmp;
        }
    }
    for (int i = 1; i < n; i++) {
        double s = b[i];
        for (int j = 0; j < i; j++) s -= a[i * n + j] * b[j];
        b[i] = s;
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int j = i + 1; j < n; j++) s -= a[i * n + j] * b[j];
        b[i] = s / a[i * n + i];
    }
}

#define J(r, c) jac[(r) * NS + (c)]

/* fast._factor: the reduced 7 x 7 matrix of I fac - J, factored */
static int factor(const double *jac, double fac, double *r, int64_t *piv, double *aux) {
    double dv = fac - J(M_VALVE, M_VALVE);
    double db = fac - J(M_BYPASS, M_BYPASS);
    double di = fac - J(M_CURRENT, M_CURRENT);
    aux[0] = dv;
    aux[1] = db;
    aux[2] = di;
    for (int a = 0; a < NC; a++) {
        int ia = F_CORE[a];
        for (int b = 0; b < NC; b++) r[a * NC + b] = -J(ia, F_CORE[b]);
        r[a * NC + a] += fac;
    }
    for (int a = 0; a < 4; a++) {
        int ia = F_CORE[a];
        r[a * NC + 0] += -J(ia, M_X_S) / fac;
        r[a * NC + 1] += -J(ia, M_X_US) / fac;
    }
    r[6 * NC + 6] += -J(M_OMEGA, M_CURRENT) * J(M_CURRENT, M_OMEGA) / di;
    return lu(r, piv);
}

/* fast._solve: (I fac - J) k = rhs with the factors of factor() */
static inline void solve(const double *jac, double fac, const double *r, const int64_t *piv, const double *aux,
                         const double *rhs, double *k) {
    double w[NC];
    double dv = aux[0], db = aux[1], di = aux[2];
    double kv = rhs[M_VALVE] / dv;
    double kb = rhs[M_BYPASS] / db;
    double bxs = rhs[M_X_S] / fac;
    double bxus = rhs[M_X_US] / fac;
    double bi = rhs[M_CURRENT] / di;
    for (int a = 0; a < 4; a++) {
        int ia = F_CORE[a];
        w[a] = rhs[ia] + J(ia, M_X_S) * bxs + J(ia, M_X_US) * bxus;
    }
    w[4] = rhs[M_Z_M] + J(M_Z_M, M_VALVE) * kv + J(M_Z_M, M_BYPASS) * kb;
    w[5] = rhs[M_V_ACF] + J(M_V_ACF, M_VALVE) * kv;
    w[6] = rhs[M_OMEGA] + J(M_OMEGA, M_CURRENT) * bi;
    lu_solve(r, piv, w);
    for (int a = 0; a < NC; a++) k[F_CORE[a]] = w[a];
    k[M_VALVE] = kv;
    k[M_BYPASS] = kb;
    k[M_X_S] = bxs + w[0] / fac;
    k[M_X_US] = bxus + w[1] / fac;
    k[M_CURRENT] = bi + J(M_CURRENT, M_OMEGA) * w[6] / di;
}

#define JQ(r, c) jq[(r) * NS + (c)]

/* fast._quad_stage: k_q = h g (rhs_q + J_q k_p) over J_q's structural non-zeros, each row in column order */
static inline void quad_stage(const double *jq, const double *kp, const double *rq, double hg, double *kq) {
    kq[M_E_ROAD] = hg * (rq[M_E_ROAD] + JQ(M_E_ROAD, M_X_US) * kp[M_X_US]);
    kq[M_E_REGEN] = hg * (rq[M_E_REGEN] + JQ(M_E_REGEN, M_CURRENT) * kp[M_CURRENT]);
    kq[M_E_COPPER] = hg * (rq[M_E_COPPER] + JQ(M_E_COPPER, M_CURRENT) * kp[M_CURRENT]);
    kq[M_E_FRICTION] = hg * (rq[M_E_FRICTION] + JQ(M_E_FRICTION, M_OMEGA) * kp[M_OMEGA]);
    kq[M_E_MOTOR_MECH] = hg * (rq[M_E_MOTOR_MECH] + JQ(M_E_MOTOR_MECH, M_Z_M) * kp[M_Z_M] +
                               JQ(M_E_MOTOR_MECH, M_OMEGA) * kp[M_OMEGA]);
    kq[M_E_LEAKAGE] =
        hg * (rq[M_E_LEAKAGE] + JQ(M_E_LEAKAGE, M_Z_M) * kp[M_Z_M] + JQ(M_E_LEAKAGE, M_OMEGA) * kp[M_OMEGA]);
    kq[M_E_PIPE] = hg * (rq[M_E_PIPE] + JQ(M_E_PIPE, M_Z_M) * kp[M_Z_M] + JQ(M_E_PIPE, M_OMEGA) * kp[M_OMEGA]);
    kq[M_E_CHECK_VALVES] = hg * (rq[M_E_CHECK_VALVES] + JQ(M_E_CHECK_VALVES, M_Z_A) * kp[M_Z_A] +
                                 JQ(M_E_CHECK_VALVES, M_Z_B) * kp[M_Z_B] + JQ(M_E_CHECK_VALVES, M_Z_M) * kp[M_Z_M]);
    kq[M_E_ACC_PORT] = hg * (rq[M_E_ACC_PORT] + JQ(M_E_ACC_PORT, M_Z_M) * kp[M_Z_M] +
                             JQ(M_E_ACC_PORT, M_V_ACF) * kp[M_V_ACF] + JQ(M_E_ACC_PORT, M_VALVE) * kp[M_VALVE]);
    kq[M_E_BYPASS] =
        hg * (rq[M_E_BYPASS] + JQ(M_E_BYPASS, M_Z_M) * kp[M_Z_M] + JQ(M_E_BYPASS, M_BYPASS) * kp[M_BYPASS]);
    kq[M_E_COMPRESSIBILITY] =
        hg * (rq[M_E_COMPRESSIBILITY] + JQ(M_E_COMPRESSIBILITY, M_V_S) * kp[M_V_S] +
              JQ(M_E_COMPRESSIBILITY, M_V_US) * kp[M_V_US] + JQ(M_E_COMPRESSIBILITY, M_Z_A) * kp[M_Z_A] +
              JQ(M_E_COMPRESSIBILITY, M_Z_B) * kp[M_Z_B] + JQ(M_E_COMPRESSIBILITY, M_Z_M) * kp[M_Z_M] +
              JQ(M_E_COMPRESSIBILITY, M_V_ACF) * kp[M_V_ACF] + JQ(M_E_COMPRESSIBILITY, M_OMEGA) * kp[M_OMEGA] +
              JQ(M_E_COMPRESSIBILITY, M_VALVE) * kp[M_VALVE] + JQ(M_E_COMPRESSIBILITY, M_BYPASS) * kp[M_BYPASS]);
    kq[M_E_PASSIVE] =
        hg * (rq[M_E_PASSIVE] + JQ(M_E_PASSIVE, M_V_S) * kp[M_V_S] + JQ(M_E_PASSIVE, M_V_US) * kp[M_V_US]);
    kq[M_E_BUMP] = hg * (rq[M_E_BUMP] + JQ(M_E_BUMP, M_X_S) * kp[M_X_S] + JQ(M_E_BUMP, M_V_S) * kp[M_V_S] +
                         JQ(M_E_BUMP, M_X_US) * kp[M_X_US] + JQ(M_E_BUMP, M_V_US) * kp[M_V_US]);
    kq[M_Q_ACC2] = hg * (rq[M_Q_ACC2] + JQ(M_Q_ACC2, M_X_S) * kp[M_X_S] + JQ(M_Q_ACC2, M_V_S) * kp[M_V_S] +
                         JQ(M_Q_ACC2, M_X_US) * kp[M_X_US] + JQ(M_Q_ACC2, M_V_US) * kp[M_V_US] +
                         JQ(M_Q_ACC2, M_Z_A) * kp[M_Z_A] + JQ(M_Q_ACC2, M_Z_B) * kp[M_Z_B]);
    kq[M_Q_TYRE2] = hg * (rq[M_Q_TYRE2] + JQ(M_Q_TYRE2, M_X_US) * kp[M_X_US]);
}

#define TA(i, j) F_TA[(i) * 6 + (j)]
#define TC(i, j) F_TC[(i) * 6 + (j)]

/* fast._quad_increment */
static inline double quad_increment(const double *qk, int r) {
    double acc = qk[5 * NQ + r];
    for (int j = 0; j < 5; j++) acc += TA(5, j) * qk[j * NQ + r];
    return acc;
}

static inline void set_road(double *u, double t, const road_t *rd) {
    road_inputs(t, rd, &u[M_U_W], &u[M_U_WD], &u[M_U_WDD]);
}

typedef struct {
    double f[NS], pw[NQ], ft[NS], qt[NQ], jac[NS * NS], jq[NQ * NS], e[NC * NC], aux[3];
    double kk[6 * NS], qk[6 * NQ], y[NS], dy[NS], dq[NQ], rp[NS], rq[NQ], kp[NS], kq[NQ];
    double wk[(NS + M_N_POWER) * NB], s0[M_N_STORED], s1[M_N_STORED], xn[NS], qacc[NQ], ch[6];
    int64_t piv[NC];
} work_t;

/* fast._stages: the six stages of one step (rodas.f's transformed form) */
static void stages(const double *x, double t, double h, work_t *W, double fac, par_t p, double *u, const road_t *rd,
                   double *stats) {
    double hg = h * F_GAMMA;
    double force, pen;
    for (int i = 0; i < 6; i++) {
        if (i == 0) {
            for (int n = 0; n < NS; n++) W->dy[n] = W->f[n];
            for (int r = 0; r < NQ; r++) W->dq[r] = W->pw[r];
        } else {
            for (int n = 0; n < NS; n++) {
                double acc = x[n];
                for (int j = 0; j < i; j++) acc += TA(i, j) * W->kk[j * NS + n];
                W->y[n] = acc;
            }
            if (F_TALPHA[i] != F_TALPHA[i - 1]) set_road(u, t + F_TALPHA[i] * h, rd);
            evaluate(W->y, u, p, W->dy, W->dq, 0, NULL, NULL, W->ft, W->qt, NULL, &force, &pen);
        }
        double hd = h * F_TD[i];
        for (int j = 0; j < i; j++) W->ch[j] = TC(i, j) / h;
        for (int n = 0; n < NS; n++) {
            double acc = W->dy[n] + hd * W->ft[n];
            for (int j = 0; j < i; j++) acc += W->ch[j] * W->kk[j * NS + n];
            W->rp[n] = acc;
        }
        for (int r = 0; r < NQ; r++) {
            double acc = W->dq[r] + hd * W->qt[r];
            for (int j = 0; j < i; j++) acc += W->ch[j] * W->qk[j * NQ + r];
            W->rq[r] = acc;
        }
        solve(W->jac, fac, W->e, W->piv, W->aux, W->rp, W->kp);
        quad_stage(W->jq, W->kp, W->rq, hg, W->kq);
        for (int n = 0; n < NS; n++) W->kk[i * NS + n] = W->kp[n];
        for (int r = 0; r < NQ; r++) W->qk[i * NQ + r] = W->kq[r];
    }
    stats[F_ST_FEVALS] += 5.0;
}

/* fast._error_norm */
static double error_norm(const double *x, const double *y, const double *k6, const double *qk, const double *qacc,
                         double rtol) {
    double err = 0.0;
    int finite = 1;
    for (int i = 0; i < NS; i++) {
        double ynew = y[i] + k6[i];
        if (!isfinite(ynew)) finite = 0;
        double a = fabs(x[i]);
        double b = fabs(ynew);
        double sk = rtol * (M_STATE_SCALE[i] + F_STATE_RELATIVE[i] * (a > b ? a : b));
        err += ipow(k6[i] / sk, 2);
    }
    for (int r = 0; r < NQ; r++) {
        double inc = quad_increment(qk, r);
        if (!isfinite(inc)) finite = 0;
        double a = fabs(qacc[r]);
        double b = fabs(qacc[r] + inc);
        double skq = rtol * (F_QUAD_SCALE + (a > b ? a : b));
        err += ipow(qk[5 * NQ + r] / skq, 2);
    }
    err = sqrt(err / (NS + NQ));
    return finite ? err : 1e10;
}

/* fast._ledger_error: a step's energy imbalance through the model's non-smooth events */
static double ledger_error(const double *x, const double *y, const double *k6, const double *qk, double w0, double w1,
                           par_t p, double *s0, double *s1, double *xn, double rtol) {
    for (int i = 0; i < NS; i++) xn[i] = y[i] + k6[i];
    double pen = end_stop_penetration(x[M_X_S] - x[M_X_US], p) + end_stop_penetration(xn[M_X_S] - xn[M_X_US], p);
    int off = p[M_P_DT0] + w0 - x[M_X_US] <= 0.0 || p[M_P_DT0] + w1 - xn[M_X_US] <= 0.0;
    if (pen <= 0.0 && !off) return 0.0;
    stored_energy(x, w0, p, s0);
    stored_energy(xn, w1, p, s1);
    double road_work = quad_increment(qk, M_E_ROAD);
    double imbalance = road_work;
    double moved = fabs(road_work);
    for (int r = 1; r < M_N_POWER; r++) {
        double inc = quad_increment(qk, r);
        imbalance -= inc;
        moved += fabs(inc);
    }
    for (int j = 0; j < M_N_STORED; j++) {
        imbalance -= s1[j] - s0[j];
        moved += fabs(s1[j] - s0[j]);
    }
    double e = fabs(imbalance) / (rtol * (F_LEDGER_STEP_TOL * moved + F_LEDGER_FLOOR));
    return isfinite(e) ? e : 1e10;
}

/* fast._next_step */
static inline double next_step(double h, double err, double hmax) {
    double fac_h = pow(err, 0.25) / 0.9;
    if (fac_h > 5.0) fac_h = 5.0;
    if (fac_h < 1.0 / F_MAX_GROWTH) fac_h = 1.0 / F_MAX_GROWTH;
    double hnew = h / fac_h;
    return hnew > hmax ? hmax : hnew;
}

/* fast.advance: integrate from t0 to t1 in place (x, and q added to); the next step size, < 0 on failure */
static double advance(double *x, double *q, double t0, double t1, double h, par_t p, double *u, const road_t *rd,
                      double rtol, double *stats, double hmax) {
    work_t W;
    for (int r = 0; r < NQ; r++) W.qacc[r] = 0.0;
    double t = t0;
    if (h <= 0.0) h = F_H_START;
    int last = 0;
    int need_jac = 1;
    double w_t = 0.0;
    double hmin = 1e-14 * dmax(1.0, fabs(t1));
    double force, pen;
    for (;;) {
        if (t + h * 1.0001 >= t1) {
            h = t1 - t;
            last = 1;
        }
        if (h < hmin) return -1.0;
        if (need_jac) {
            set_road(u, t, rd);
            w_t = u[M_U_W];
            evaluate(x, u, p, W.f, W.pw, 1, W.jac, W.jq, W.ft, W.qt, W.wk, &force, &pen);
            stats[F_ST_JEVALS] += 1.0;
            stats[F_ST_FEVALS] += 1.0;
            need_jac = 0;
        }
        double fac = 1.0 / (h * F_GAMMA);
        if (!factor(W.jac, fac, W.e, W.piv, W.aux)) {
            h *= 0.25;
            last = 0;
            stats[F_ST_REJECTED] += 1.0;
            continue;
        }
        stages(x, t, h, &W, fac, p, u, rd, stats);
        const double *k6 = W.kk + 5 * NS;
        double err = error_norm(x, W.y, k6, W.qk, W.qacc, rtol);
        double e_led = ledger_error(x, W.y, k6, W.qk, w_t, u[M_U_W], p, W.s0, W.s1, W.xn, rtol);
        if (e_led > err) err = e_led;
        double hnew = next_step(h, err, hmax);
        if (err <= 1.0) {
            for (int i = 0; i < NS; i++) x[i] = W.y[i] + k6[i];
            for (int r = 0; r < NQ; r++) W.qacc[r] += quad_increment(W.qk, r);
            t += h;
            stats[F_ST_STEPS] += 1.0;
            double pn = end_stop_penetration(x[M_X_S] - x[M_X_US], p); /* fast._penetration_seen */
            if (pn > stats[F_ST_MAXPEN]) stats[F_ST_MAXPEN] = pn;
            if (h < stats[F_ST_HMIN]) stats[F_ST_HMIN] = h;
            need_jac = 1;
            if (last) {
                for (int r = 0; r < NQ; r++) q[r] += W.qacc[r];
                return hnew;
            }
            h = hnew;
        } else {
            stats[F_ST_REJECTED] += 1.0;
            last = 0;
            h = hnew < h ? hnew : 0.5 * h;
        }
    }
}

/* fast.settle_current: a load jump's electrical transient as a closed-form initial layer */
static inline void settle_current(double *x, double *q, par_t p, double load) {
    double r = p[M_P_RIN] + load;
    double tau = p[M_P_LIN] / r;
    double i0 = x[M_CURRENT], om0 = x[M_OMEGA];
    double d = i0 - p[M_P_KG] * om0 / r;
    double om1 = om0 - p[M_P_KG] * d * tau / p[M_P_J];
    double i1 = p[M_P_KG] * om1 / r;
    double released = 0.5 * p[M_P_LIN] * (i0 * i0 - i1 * i1) + 0.5 * p[M_P_J] * (om0 * om0 - om1 * om1);
    x[M_CURRENT] = i1;
    x[M_OMEGA] = om1;
    q[M_E_REGEN] += released * load / r;
    q[M_E_COPPER] += released * p[M_P_RIN] / r;
}

/* fast.interval: one control interval at held load [ohm], valve and bypass openings */
static double interval(double *x, double *q, double *u, par_t p, const road_t *rd, double t0, double t1, double h,
                       double load, double valve, double bypass, double rtol, double *stats, double hmax, int settle) {
    if (load != u[M_U_RL]) {
        if (settle && load < 1e300 && u[M_U_RL] < 1e300 && p[M_P_PASSIVE] < 0.5) {
            settle_current(x, q, p, load);
        } else {
            double tau_e = p[M_P_LIN] / (p[M_P_RIN] + load);
            h = dmin(h, F_H_JUMP_FACTOR * tau_e);
        }
    }
    u[M_U_RL] = load;
    u[M_U_VALVE] = valve;
    u[M_U_BYPASS] = bypass;
    return advance(x, q, t0, t1, h, p, u, rd, rtol, stats, hmax);
}

/* --------------------------------------------------------------------------------------- rewards' kernels */
/* rewards.combine_kernel */
static inline double combine_kernel(const double *terms, const double *spec, double *excess_out) {
    double excess = -terms[R_T_COMFORT] - ipow(spec[R_S_LIMIT], 2);
    excess = excess > 0.0 ? excess : 0.0;
    *excess_out = excess;
    if (spec[R_S_MODE] < 0.5)
        return spec[R_S_PW] * terms[R_T_POWER] + spec[R_S_CW] * terms[R_T_COMFORT] + spec[R_S_TW] * terms[R_T_TRAVEL] +
               terms[R_T_END];
    return terms[R_T_POWER] - spec[R_S_CPEN] * excess + terms[R_T_END];
}

/* rewards.terms_kernel */
static inline void terms_kernel(double power_w, double accel_ms, double travel_m, int hard_impact, double road_power,
                                double passive_accel, double end_stop_penalty, double *out) {
    double b = R_REWARD_TERM_BOUND;
    if (!(isfinite(power_w) && isfinite(accel_ms))) {
        out[R_T_POWER] = out[R_T_COMFORT] = out[R_T_TRAVEL] = 0.0;
        out[R_T_END] = -end_stop_penalty;
        return;
    }
    double pt = power_w / road_power;
    out[R_T_POWER] = pt > b ? b : (pt < -b ? -b : pt);
    double ct = -accel_ms / (passive_accel * passive_accel);
    out[R_T_COMFORT] = ct > -b ? ct : -b;
    double tt = -(ipow(travel_m / R_TRAVEL_SCALE, 2));
    out[R_T_TRAVEL] = tt > -b ? tt : -b;
    out[R_T_END] = hard_impact ? -end_stop_penalty : 0.0;
}

/* ------------------------------------------------------------------------------------------- the engine */
/* engine.CarArrays as pointers (every array C-contiguous, rows of the widths below) */
typedef struct {
    double *X, *Q, *LQ, *L0, *CMD, *LAST, *US, *SC, *ST, *P, *knots, *z, *dz;
    int64_t *off;
    double *CFG;
    int64_t *ICFG;
    double *OBS, *INFO, *ES;
    int64_t n_last, n_obs; /* row widths of LAST and OBS */
} cars_t;

#define ROW(a, width, i) ((a) + (int64_t)(i) * (width))

static inline road_t car_road(const cars_t *S, int64_t i) {
    road_t rd;
    int64_t a = S->off[i], b = S->off[i + 1];
    rd.knots = S->knots + a;
    rd.z = S->z + a;
    rd.dz = S->dz + a;
    rd.n = b - a;
    double *sc = ROW(S->SC, L_N_SC, i);
    rd.x_start = sc[L_SC_XSTART];
    rd.speed = sc[L_SC_SPEED];
    return rd;
}

/* engine.apply_action */
static void apply_action(int64_t i, const double *A, int64_t a_cols, const cars_t *S) {
    const double *CFG = S->CFG;
    const int64_t *ICFG = S->ICFG;
    double *last = ROW(S->LAST, S->n_last, i), *cmd = ROW(S->CMD, 3, i);
    double lo = CFG[L_CF_LO], hi = CFG[L_CF_HI];
    for (int64_t j = 0; j < ICFG[L_IC_NACT]; j++) {
        double v = A[i * a_cols + j];
        v = v < -1.0 ? -1.0 : (v > 1.0 ? 1.0 : v);
        last[j] = v;
        int64_t inp = ICFG[L_IC_ACT + j];
        if (inp == L_CMD_LOAD)
            cmd[L_CMD_LOAD] = lo * pow(hi / lo, (v + 1.0) / 2.0);
        else
            cmd[inp] = pow((v + 1.0) / 2.0, CFG[L_CF_OPEN_EXP]);
    }
}

/* engine.observe */
static void observe(int64_t i, const cars_t *S, const road_t *rd) {
    const double *CFG = S->CFG;
    const int64_t *ICFG = S->ICFG;
    double *sc = ROW(S->SC, L_N_SC, i), *cmd = ROW(S->CMD, 3, i), *last = ROW(S->LAST, S->n_last, i);
    double *es = ROW(S->ES, N_ES, i), *x = ROW(S->X, NS, i);
    double speed = sc[L_SC_SPEED];
    double *u = es + ES_U, *out = es + ES_OUT;
    road_inputs(sc[L_SC_T], rd, &u[M_U_W], &u[M_U_WD], &u[M_U_WDD]);
    u[M_U_RL] = cmd[L_CMD_LOAD];
    u[M_U_VALVE] = cmd[L_CMD_VALVE];
    u[M_U_BYPASS] = cmd[L_CMD_BYPASS];
    par_t p = ROW(S->P, M_N_PARAM, i);
    outputs(x, u, p, out);
    double pr = p[M_P_PR];
    double *raw = es + ES_RAW;
    raw[L_S_TRAVEL] = out[M_O_TRAVEL];
    raw[L_S_TRAVEL_RATE] = x[M_V_S] - x[M_V_US];
    raw[L_S_BODY_VEL] = x[M_V_S];
    raw[L_S_WHEEL_VEL] = x[M_V_US];
    raw[L_S_BODY_ACC] = out[M_O_ACC];
    raw[L_S_PA] = out[M_O_PA] - pr;
    raw[L_S_PB] = out[M_O_PB] - pr;
    raw[L_S_PM] = out[M_O_PM] - pr;
    raw[L_S_PAC] = out[M_O_PAC] - pr;
    raw[L_S_OMEGA] = x[M_OMEGA];
    raw[L_S_CURRENT] = x[M_CURRENT];
    double *obs = ROW(S->OBS, S->n_obs, i);
    int64_t n = ICFG[L_IC_NSENS];
    double clip = CFG[L_CF_CLIP];
    for (int64_t k = 0; k < n; k++) obs[k] = raw[ICFG[L_IC_SENS + k]] / CFG[L_CF_SCALE + k];
    int64_t na = ICFG[L_IC_NACT];
    for (int64_t j = 0; j < na; j++) obs[n + j] = last[j];
    obs[n + na] = speed / CFG[L_CF_SPEED_SCALE];
    int64_t npv = ICFG[L_IC_NPREV];
    if (npv > 0) {
        double x_wheel = sc[L_SC_XSTART] + speed * sc[L_SC_T];
        double x_last = rd->knots[rd->n - 1];
        for (int64_t k = 0; k < npv; k++) {
            double xq = x_wheel + CFG[L_CF_PREV_DIST] * (double)(k + 1) / (double)npv;
            double hv, d1, d2;
            hermite(xq < x_last ? xq : x_last, rd->knots, rd->z, rd->dz, rd->n, &hv, &d1, &d2);
            obs[n + na + 1 + k] = (hv - u[M_U_W]) / CFG[L_CF_PREV_SCALE];
        }
    }
    for (int64_t k = 0; k < n + na + 1 + npv; k++) {
        double v = obs[k];
        if (!(v <= clip))
            obs[k] = clip;
        else if (v < -clip)
            obs[k] = -clip;
    }
}

/* engine._ledger: the episode's energy ledger at its end */
static void ledger(int64_t i, const cars_t *S, const road_t *rd) {
    double *sc = ROW(S->SC, L_N_SC, i), *lq = ROW(S->LQ, NQ, i), *l0 = ROW(S->L0, M_N_STORED, i);
    double w, wd, wdd;
    road_inputs(sc[L_SC_T], rd, &w, &wd, &wdd);
    double *stored = ROW(S->ES, N_ES, i) + ES_STORED;
    stored_energy(ROW(S->X, NS, i), w, ROW(S->P, M_N_PARAM, i), stored);
    double road = lq[M_E_ROAD];
    double out = 0.0;
    for (int r = 1; r < M_N_POWER; r++) out += lq[r];
    double ds = 0.0, swing = 0.0;
    for (int j = 0; j < M_N_STORED; j++) {
        ds += stored[j] - l0[j];
        swing += fabs(stored[j] - l0[j]);
    }
    double residual = road - out - ds;
    double scale = dmax(dmax(fabs(road), out), swing);
    double *row = ROW(S->INFO, L_N_INFO, i);
    row[L_I_LED_ROAD] = road;
    row[L_I_LED_REGEN] = lq[M_E_REGEN];
    row[L_I_LED_RES] = residual;
    row[L_I_LED_REL] = scale > 0.0 ? residual / scale : 0.0;
}

/* engine.finish: observation, reward terms and reward, termination, truncation, ledger, info */
static void finish(int64_t i, int failed, const cars_t *S, const road_t *rd) {
    observe(i, S, rd);
    const double *CFG = S->CFG;
    const int64_t *ICFG = S->ICFG;
    double *sc = ROW(S->SC, L_N_SC, i), *st = ROW(S->ST, F_N_STATS, i), *cmd = ROW(S->CMD, 3, i);
    double *q = ROW(S->Q, NQ, i), *lq = ROW(S->LQ, NQ, i), *x = ROW(S->X, NS, i);
    double *es = ROW(S->ES, N_ES, i);
    par_t p = ROW(S->P, M_N_PARAM, i);
    double *out = es + ES_OUT;
    double dt = CFG[L_CF_DT];
    double valve = ICFG[L_IC_VALVE_ACT] ? cmd[L_CMD_VALVE] : 0.0;
    double bypass = ICFG[L_IC_BYPASS_ACT] ? cmd[L_CMD_BYPASS] : 0.0;
    double power = q[M_E_REGEN] / dt - CFG[L_CF_ACT_POWER] * (valve + bypass);
    double accel_ms = q[M_Q_ACC2] / dt;
    accel_ms = accel_ms > 0.0 ? accel_ms : 0.0;
    double pen = st[F_ST_MAXPEN];
    st[F_ST_MAXPEN] = 0.0;
    int code = L_T_NONE;
    if (failed) {
        code = L_T_SOLVER;
    } else {
        for (int k = 0; k < NS; k++)
            if (!isfinite(x[k])) code = L_T_NONFINITE;
        double pmax = out[M_O_PA];
        if (out[M_O_PB] > pmax) pmax = out[M_O_PB];
        if (out[M_O_PM] > pmax) pmax = out[M_O_PM];
        if (code == L_T_NONE && pmax > CFG[L_CF_PMAX])
            code = L_T_PRESSURE;
        else if (code == L_T_NONE && pen > p[M_P_HARD])
            code = L_T_IMPACT;
    }
    const double *spec = CFG + L_CF_SPEC;
    double *terms = es + ES_TERMS;
    terms_kernel(power, accel_ms, out[M_O_TRAVEL], code == L_T_IMPACT, sc[L_SC_PROAD], sc[L_SC_APASS], spec[R_S_PEN],
                 terms);
    double excess;
    double reward = combine_kernel(terms, spec, &excess);
    double x_pos = sc[L_SC_XSTART] + sc[L_SC_SPEED] * sc[L_SC_T];
    int trunc = code == L_T_NONE && x_pos >= sc[L_SC_XEND] - 1e-9;
    for (int r = 0; r < NQ; r++) lq[r] += q[r];
    double *row = ROW(S->INFO, L_N_INFO, i);
    row[L_I_REWARD] = reward;
    row[L_I_T_POWER] = terms[R_T_POWER];
    row[L_I_T_COMFORT] = terms[R_T_COMFORT];
    row[L_I_T_TRAVEL] = terms[R_T_TRAVEL];
    row[L_I_T_END] = terms[R_T_END];
    row[L_I_EXCESS] = -excess;
    row[L_I_POWER] = power;
    row[L_I_REGEN] = q[M_E_REGEN] / dt;
    row[L_I_ACC_RMS] = sqrt(accel_ms);
    row[L_I_FORCE] = out[M_O_FORCE];
    row[L_I_TYRE] = out[M_O_TYRE];
    row[L_I_TRAVEL] = out[M_O_TRAVEL];
    row[L_I_PEN] = pen;
    row[L_I_LOAD] = cmd[L_CMD_LOAD];
    row[L_I_VALVE] = cmd[L_CMD_VALVE];
    row[L_I_BYPASS] = cmd[L_CMD_BYPASS];
    row[L_I_PROAD] = sc[L_SC_PROAD];
    row[L_I_APASS] = sc[L_SC_APASS];
    row[L_I_SPEED] = sc[L_SC_SPEED];
    row[L_I_XPOS] = x_pos;
    row[L_I_TIME] = sc[L_SC_T];
    row[L_I_CODE] = (double)code;
    row[L_I_TRUNC] = trunc ? 1.0 : 0.0;
    row[L_I_ACC] = out[M_O_ACC];
    row[L_I_COST] = accel_ms / (sc[L_SC_APASS] * sc[L_SC_APASS]);
    if (code != L_T_NONE || trunc) {
        ledger(i, S, rd);
        sc[L_SC_DONE] = 1.0;
    }
}

/* engine._interval */
static inline double car_interval(int64_t i, const cars_t *S, double t0, double t1, const road_t *rd) {
    const double *CFG = S->CFG;
    double *sc = ROW(S->SC, L_N_SC, i), *cmd = ROW(S->CMD, 3, i);
    return interval(ROW(S->X, NS, i), ROW(S->Q, NQ, i), ROW(S->US, M_N_INPUT, i), ROW(S->P, M_N_PARAM, i), rd, t0, t1,
                    sc[L_SC_H], cmd[L_CMD_LOAD], cmd[L_CMD_VALVE], cmd[L_CMD_BYPASS], CFG[L_CF_RTOL],
                    ROW(S->ST, F_N_STATS, i), CFG[L_CF_HMAX], CFG[L_CF_SETTLE] > 0.5);
}

/* engine.car_step */
static void car_step(int64_t i, const cars_t *S, const double *A, int64_t a_cols) {
    apply_action(i, A, a_cols, S);
    double *sc = ROW(S->SC, L_N_SC, i), *q = ROW(S->Q, NQ, i);
    double t0 = sc[L_SC_T];
    double t1 = t0 + S->CFG[L_CF_DT];
    for (int r = 0; r < NQ; r++) q[r] = 0.0;
    road_t rd = car_road(S, i);
    double h = car_interval(i, S, t0, t1, &rd);
    if (h >= 0.0) sc[L_SC_H] = h;
    sc[L_SC_T] = t1;
    finish(i, h < 0.0, S, &rd);
}

/* engine.car_start */
static int car_start(int64_t i, int64_t n_w, double t_w, const cars_t *S) {
    double *sc = ROW(S->SC, L_N_SC, i);
    road_t rd = car_road(S, i);
    for (int64_t k = 0; k < n_w; k++) {
        double t1 = (double)(k + 1) * t_w / (double)n_w;
        double h = car_interval(i, S, sc[L_SC_T], t1, &rd);
        if (h < 0.0) return 0;
        sc[L_SC_H] = h;
        sc[L_SC_T] = t1;
    }
    double *q = ROW(S->Q, NQ, i), *lq = ROW(S->LQ, NQ, i);
    for (int r = 0; r < NQ; r++) {
        q[r] = 0.0;
        lq[r] = 0.0;
    }
    ROW(S->ST, F_N_STATS, i)[F_ST_MAXPEN] = 0.0;
    double w, wd, wdd;
    road_inputs(sc[L_SC_T], &rd, &w, &wd, &wdd);
    stored_energy(ROW(S->X, NS, i), w, ROW(S->P, M_N_PARAM, i), ROW(S->L0, M_N_STORED, i));
    observe(i, S, &rd);
    sc[L_SC_DONE] = 0.0;
    return 1;
}

/* ------------------------------------------------------------------------------------- the exported calls */
/* engine.run_cars: start (n_w given) or step the listed cars, on up to `threads` threads */
static void run_cars(const cars_t *S, const int64_t *cars, int64_t n_cars, const double *A, int64_t a_cols,
                     const int64_t *n_w, const double *t_w, uint8_t *ok, int64_t start, int64_t threads) {
    int64_t k;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) num_threads((int)threads) if (threads > 1 && n_cars > 1)
#endif
    for (k = 0; k < n_cars; k++) {
        if (start)
            ok[k] = (uint8_t)car_start(cars[k], n_w[k], t_w[k], S);
        else
            car_step(cars[k], S, A, a_cols);
    }
}

#ifndef RHES_SOURCE_DIGEST
#define RHES_SOURCE_DIGEST "unknown"
#endif

/* The Python module: each function takes integers (array addresses, numpy's ``a.ctypes.data``, and counts) and
   floats, parsed without ctypes' per-argument conversion (a single env's step calls run_cars once a step: ctypes
   took about 15 us of it, this well under one). rhes_gym.native checks the arrays behind the addresses. */
#define ADDR(T, v) ((T)(intptr_t)(v))

/* args by a format of 'i' (an integer: address or count) and 'd' (a float), in order */
static int parse(PyObject *const *args, Py_ssize_t nargs, const char *name, const char *fmt, long long *iv,
                 double *dv) {
    Py_ssize_t n = (Py_ssize_t)strlen(fmt);
    if (nargs != n) {
        PyErr_Format(PyExc_TypeError, "%s takes %zd arguments (%zd given)", name, n, nargs);
        return 0;
    }
    int ni = 0, nd = 0;
    for (Py_ssize_t k = 0; k < n; k++) {
        if (fmt[k] == 'i') {
            iv[ni] = PyLong_AsLongLong(args[k]);
            if (iv[ni] == -1 && PyErr_Occurred()) return 0;
            ni++;
        } else {
            dv[nd] = PyFloat_AsDouble(args[k]);
            if (dv[nd] == -1.0 && PyErr_Occurred()) return 0;
            nd++;
        }
    }
    return 1;
}

/* run_cars(S, cars, n_cars, A, a_cols, n_w, t_w, ok, start, threads): engine.run_cars */
static PyObject *py_run_cars(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    long long v[10];
    if (!parse(args, nargs, "run_cars", "iiiiiiiiii", v, NULL)) return NULL;
    const cars_t *S = ADDR(const cars_t *, v[0]);
    if (v[9] > 1 && v[2] > 1) {
        Py_BEGIN_ALLOW_THREADS run_cars(S, ADDR(const int64_t *, v[1]), v[2], ADDR(const double *, v[3]), v[4],
                                        ADDR(const int64_t *, v[5]), ADDR(const double *, v[6]), ADDR(uint8_t *, v[7]),
                                        v[8], v[9]);
        Py_END_ALLOW_THREADS
    } else {
        run_cars(S, ADDR(const int64_t *, v[1]), v[2], ADDR(const double *, v[3]), v[4], ADDR(const int64_t *, v[5]),
                 ADDR(const double *, v[6]), ADDR(uint8_t *, v[7]), v[8], v[9]);
    }
    Py_RETURN_NONE;
}

/* car_part(S, part, i, A, a_cols, failed): engine.apply_action (part 0), engine.finish (1), or engine.car_start with
   no warm-up interval (2: the ledger's start and the first observation); returns car_start's success (else 1) */
static PyObject *py_car_part(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    long long v[6];
    if (!parse(args, nargs, "car_part", "iiiiii", v, NULL)) return NULL;
    const cars_t *S = ADDR(const cars_t *, v[0]);
    int64_t i = v[2];
    road_t rd = car_road(S, i);
    long r = 1;
    if (v[1] == 0)
        apply_action(i, ADDR(const double *, v[3]), v[4], S);
    else if (v[1] == 1)
        finish(i, (int)v[5], S, &rd);
    else
        r = car_start(i, 0, 0.0, S);
    return PyLong_FromLong(r);
}

/* interval(x, q, u, p, knots, z, dz, n_knots, x_start, speed, t0, t1, h, load, valve, bypass, rtol, stats, hmax,
   settle): solvers.fast.interval; the next step size, < 0 on failure */
static PyObject *py_interval(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    long long v[10];
    double d[10];
    if (!parse(args, nargs, "interval", "iiiiiiiidddddddddidi", v, d)) return NULL;
    road_t rd = {ADDR(const double *, v[4]), ADDR(const double *, v[5]), ADDR(const double *, v[6]), v[7], d[0], d[1]};
    double h = interval(ADDR(double *, v[0]), ADDR(double *, v[1]), ADDR(double *, v[2]), ADDR(const double *, v[3]),
                        &rd, d[2], d[3], d[4], d[5], d[6], d[7], d[8], ADDR(double *, v[8]), d[9], (int)v[9]);
    return PyFloat_FromDouble(h);
}

/* evaluate(x, u, p, f, pw, want_jac, jac, jq, ft, qt): model.evaluate (its workspace its own); the body
   acceleration [m/s^2] */
static PyObject *py_evaluate(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    long long v[10];
    if (!parse(args, nargs, "evaluate", "iiiiiiiiii", v, NULL)) return NULL;
    double wk[(NS + M_N_POWER) * NB], force, pen;
    double acc = evaluate(ADDR(const double *, v[0]), ADDR(const double *, v[1]), ADDR(const double *, v[2]),
                          ADDR(double *, v[3]), ADDR(double *, v[4]), (int)v[5], ADDR(double *, v[6]),
                          ADDR(double *, v[7]), ADDR(double *, v[8]), ADDR(double *, v[9]), wk, &force, &pen);
    return PyFloat_FromDouble(acc);
}

/* outputs(x, u, p, out): model.outputs */
static PyObject *py_outputs(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    long long v[4];
    if (!parse(args, nargs, "outputs", "iiii", v, NULL)) return NULL;
    outputs(ADDR(const double *, v[0]), ADDR(const double *, v[1]), ADDR(const double *, v[2]), ADDR(double *, v[3]));
    Py_RETURN_NONE;
}

/* stored_energy(x, w, p, out): model.stored_energy at road height w [m] */
static PyObject *py_stored_energy(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    long long v[3];
    double d[1];
    if (!parse(args, nargs, "stored_energy", "idii", v, d)) return NULL;
    stored_energy(ADDR(const double *, v[0]), d[0], ADDR(const double *, v[1]), ADDR(double *, v[2]));
    Py_RETURN_NONE;
}

/* road_inputs(t, knots, z, dz, n_knots, x_start, speed): road.road_inputs, (w [m], dw/dt [m/s], d2w/dt2 [m/s^2]) */
static PyObject *py_road_inputs(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    long long v[4];
    double d[3];
    if (!parse(args, nargs, "road_inputs", "diiiidd", v, d)) return NULL;
    road_t rd = {ADDR(const double *, v[0]), ADDR(const double *, v[1]), ADDR(const double *, v[2]), v[3], d[1], d[2]};
    double w, wd, wdd;
    road_inputs(d[0], &rd, &w, &wd, &wdd);
    return Py_BuildValue("(ddd)", w, wd, wdd);
}

/* hermite_many(xq, n, knots, z, dz, n_knots, out_z, out_dz): road._hermite_arrays, heights [m] and slopes [-] */
static PyObject *py_hermite_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    long long v[8];
    if (!parse(args, nargs, "hermite_many", "iiiiiiii", v, NULL)) return NULL;
    const double *xq = ADDR(const double *, v[0]);
    double *oz = ADDR(double *, v[6]), *odz = ADDR(double *, v[7]);
    for (long long j = 0; j < v[1]; j++) {
        double d2;
        hermite(xq[j], ADDR(const double *, v[2]), ADDR(const double *, v[3]), ADDR(const double *, v[4]), v[5], &oz[j],
                &odz[j], &d2);
    }
    Py_RETURN_NONE;
}

/* layout(): the array widths this build was compiled with, checked by rhes_gym.native against the Python side */
static PyObject *py_layout(PyObject *self, PyObject *unused) {
    (void)self;
    (void)unused;
    return Py_BuildValue("(LLLLLLLLLLLL)", (long long)NS, (long long)NQ, (long long)M_N_PARAM, (long long)L_N_SC,
                         (long long)L_N_INFO, (long long)L_N_CFG, (long long)L_N_ICFG, (long long)N_ES,
                         (long long)F_N_STATS, (long long)M_N_INPUT, (long long)M_N_STORED, (long long)sizeof(cars_t));
}

#define FAST(name) {#name, (PyCFunction)(void (*)(void))py_##name, METH_FASTCALL, NULL}
static PyMethodDef rhes_methods[] = {FAST(run_cars),    FAST(car_part),      FAST(interval),
                                     FAST(evaluate),    FAST(outputs),       FAST(stored_energy),
                                     FAST(road_inputs), FAST(hermite_many), {"layout", py_layout, METH_NOARGS, NULL},
                                     {NULL, NULL, 0, NULL}};
static struct PyModuleDef rhes_module = {PyModuleDef_HEAD_INIT, "_core",
                                         "rhes-gym's compiled core (rhes_gym.native wraps it)", -1, rhes_methods};

PyMODINIT_FUNC PyInit__core(void) {
    PyObject *m = PyModule_Create(&rhes_module);
    if (m != NULL && PyModule_AddStringConstant(m, "DIGEST", RHES_SOURCE_DIGEST) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
