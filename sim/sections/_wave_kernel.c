/* Panel integrals of the wave part of the 2D pulsating-source Green function, compiled.
 *
 * The same quantities as the numpy path of sim/sections/panel_integrals.py (wave_integrals), which
 * stays the reference and the fallback where this module cannot be built:
 *
 *   W = -2 Re[e^{nu Z} E1(nu Z)] + 2 pi i e^{nu conj(Z)},  Z = (z + zeta) + i |y - eta|,
 *
 * integrated over straight source panels analytically with
 * d/dZ [e^{nu Z} E1(nu Z)] = nu e^{nu Z} E1(nu Z) - 1/Z (Frank 1967; Wehausen and Laitone 1960,
 * section 13). With f = e^w E1(w), e = e^w, g = f + ln w (g(0) = -gamma) and, on a piece of a
 * panel where s = sign(y - eta) is constant, c = 1 / (t_zeta - i s t_eta):
 *
 *   nu int W dl     = -2 Re(Delta g c) + 2 pi i conj(Delta e c),
 *   int dW/dn_p dl  = -2 Re(Delta f kappa) + 2 pi i conj(Delta e kappa),  kappa = c (n_z + i s n_y),
 *
 * Delta the difference between the piece's ends; a panel crossing the vertical through the field
 * point is split there. f = e^w E1(w) (Abramowitz and Stegun 1964): the power series 5.1.11 below
 * |w| = 6, the Taylor series about the nearest centre of a log-polar table (built in Python from
 * exp_e1, passed in) from 6 to 40, the asymptotic expansion 5.1.51 above 40.
 *
 * One function, wave_integrals(p, nodes, valid, nu, normal, w_out, d_out, w0, coef, d_r, d_t, n_t, n_terms),
 * on C-contiguous buffers (complex128 unless said): p (nf,) field points y + i z; nodes (nn,);
 * valid (nn,) uint8, 0 at the last node of each chain (no panel); nu (n_nu,) float64;
 * normal (n_grad,) unit normals n_y + i n_z of the first n_grad field points; w_out
 * (n_nu, nf, nn) and d_out (n_nu, n_grad, nn) written; w0 (n_c,) table centres, coef (n_c, terms)
 * Taylor coefficients f^(n)(w0) / n!; d_r, d_t the table's cells in ln|w| and arg w; n_t its
 * number of angles, n_terms of powers.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SOURCE_VERSION 2   /* raised with every change of this file: sim.sections.panel_integrals checks it */
#define SERIES_RADIUS 6.0
#define ASYMPTOTIC_RADIUS 40.0
#define ASYMPTOTIC_TERMS 21
#define SERIES_TERMS 42      /* powers 0 .. 41, in pairs (41 are needed below |w| = 6: remainder < 1e-16) */
#define SERIES_PAIRS 21
#define EULER_GAMMA 0.57721566490153286061
#define TWO_PI 6.28318530717958647693

typedef double v2d __attribute__((vector_size(16), aligned(8)));   /* (re, im), gcc and clang; loads need
                                                                  * only a double's alignment (numpy's) */
typedef double v4d __attribute__((vector_size(32), aligned(8)));   /* two of them */

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
/* the values at a point built twice, for AVX2 with FMA and for the baseline, chosen at load time */
#define MULTIVERSION __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define MULTIVERSION
#endif

typedef struct {
    const double complex *w0;
    const double complex *coef;
    Py_ssize_t n_c;
    int terms;
    int n_r;
    int n_t;
    double d_r;
    double d_t;
    double log_r0;
} taylor_table;

/* The frequencies of a call, ascending, with the series coefficients of the rays w = nu z
 * (as sim.sections.exponential_integral.ExpE1Rays): e^w = sum_n (nu^n / n!) z^n and
 * P = sum_n H_n (nu^n / n!) z^n, H_n the harmonic numbers, so that f = P - (gamma + ln w) e^w. */
typedef struct {
    const double *nu;
    double *log_nu;
    v4d *vand;         /* [i][m] nu_i^n / n! for n = 2m, 2m, 2m + 1, 2m + 1 */
    v4d *hvand;        /* [i][m] H_n nu_i^n / n!, the same */
    Py_ssize_t n;
} rays;

/* Values at one point Z for every frequency i: f = e^w E1(w), e = e^w and g - ln nu, g = f + ln w
 * (g(0) = -gamma), each as real and imaginary parts, at [i * st]. */
typedef struct {
    double *fr, *fi, *er, *ei, *gr, *gi;
    Py_ssize_t st;
} values;

#define TERMS_PER_UNIT 64.0
#define TERMS_TABLE 386      /* entries up to |w| = 6 at 1/64 steps, and one beyond */

static double asym_coef[ASYMPTOTIC_TERMS];
static double harmonic[SERIES_TERMS];
static int series_terms[TERMS_TABLE + 1];

/* Number of powers 0 .. K-1 of the series below |w| = r: H_n r^n / n! < 1e-18 from K on. */
static int terms_for_radius(double r)
{
    double term = 1.0;
    for (int n = 1; n < SERIES_TERMS; ++n) {
        term *= r / n;
        if (term * harmonic[n] < 1e-18 && r < n + 1)
            return n;
    }
    return SERIES_TERMS;
}

static inline v2d cmul(v2d a, v2d b) { return (v2d){a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]}; }

/* f about the nearest centre of the log-polar table: 10-term Taylor series in w - w0. */
static inline v2d taylor_f(double wr, double wi, double log_r, double th, const taylor_table *tab)
{
    double fr = (log_r - tab->log_r0) / tab->d_r, ft = (th - 0.5 * M_PI) / tab->d_t;
    /* clamped as doubles, then cast (a cast of a value out of the int range is undefined) */
    int ir = fr > 0.0 ? (fr < tab->n_r - 1 ? (int)fr : tab->n_r - 1) : 0;
    int it = ft > 0.0 ? (ft < tab->n_t - 1 ? (int)ft : tab->n_t - 1) : 0;
    Py_ssize_t idx = (Py_ssize_t)ir * tab->n_t + it;
    v2d d = {wr - creal(tab->w0[idx]), wi - cimag(tab->w0[idx])};
    const v2d *cc = (const v2d *)(tab->coef + idx * tab->terms);
    /* Estrin's scheme in d^2 (shorter dependency chains than Horner) */
    v2d d2 = cmul(d, d), acc = cc[tab->terms - 1];
    int j = tab->terms - 1;
    if (j % 2 == 0) {
        acc = cc[j];
        j -= 1;
    } else {
        acc = cc[j - 1] + cmul(cc[j], d);
        j -= 2;
    }
    for (; j >= 1; j -= 2)
        acc = cc[j - 1] + cmul(cc[j], d) + cmul(acc, d2);
    return acc;
}

MULTIVERSION static void point_values(double x, double y, const rays *rs, const taylor_table *tab, values v)
{
    Py_ssize_t n_nu = rs->n, st = v.st;
    double az = hypot(x, y);
    if (az == 0.0) {
        for (Py_ssize_t i = 0; i < n_nu; ++i) {
            v.fr[i * st] = v.fi[i * st] = 0.0;   /* taken as 0, as the numpy path does (it enters only the
                                                  * normal derivative at a field point on z = 0: none in closefit) */
            v.er[i * st] = 1.0;
            v.ei[i * st] = 0.0;
            v.gr[i * st] = -EULER_GAMMA - rs->log_nu[i];
            v.gi[i * st] = 0.0;
        }
        return;
    }
    double lnr = log(az), th = atan2(y, x);
    Py_ssize_t i_s = 0, i_a;
    while (i_s < n_nu && rs->nu[i_s] * az < SERIES_RADIUS)
        ++i_s;
    i_a = i_s;
    while (i_a < n_nu && rs->nu[i_a] * az < ASYMPTOTIC_RADIUS)
        ++i_a;
    if (i_s > 0) {
        /* the rows below |w| = 6: powers of z once (by halves: short dependency chains), then per
         * row a sum over as many powers as its |w| needs (terms_for_radius, read off a table at the
         * next step of |w| up) */
        int k_max = series_terms[(int)(rs->nu[i_s - 1] * az * TERMS_PER_UNIT) + 1];
        v4d zz[SERIES_PAIRS];                   /* (z^2m, z^(2m+1)) as (re, im, re, im) */
        v2d z1 = {x, y}, ze[SERIES_PAIRS];       /* z^2m by halves: short dependency chains */
        int m_max = (k_max + 1) / 2;
        ze[0] = (v2d){1.0, 0.0};
        ze[1] = cmul(z1, z1);
        for (int m = 2; m < m_max; ++m)
            ze[m] = cmul(ze[m / 2], ze[m - m / 2]);
        for (int m = 0; m < m_max; ++m) {
            v2d zq = cmul(ze[m], z1);
            zz[m] = (v4d){ze[m][0], ze[m][1], zq[0], zq[1]};
        }
        for (Py_ssize_t i = 0; i < i_s; ++i) {
            int k = series_terms[(int)(rs->nu[i] * az * TERMS_PER_UNIT) + 1];
            int m_row = (k + 1) / 2;
            const v4d *c = rs->vand + i * SERIES_PAIRS, *h = rs->hvand + i * SERIES_PAIRS;
            /* two partial sums of each series: independent chains for the pipeline */
            v4d e0 = {0.0, 0.0, 0.0, 0.0}, e1 = e0, p0 = e0, p1 = e0;
            int m = 0;
            for (; m + 1 < m_row; m += 2) {
                e0 += c[m] * zz[m];
                p0 += h[m] * zz[m];
                e1 += c[m + 1] * zz[m + 1];
                p1 += h[m + 1] * zz[m + 1];
            }
            if (m < m_row) {
                e0 += c[m] * zz[m];
                p0 += h[m] * zz[m];
            }
            v4d e4 = e0 + e1, p4 = p0 + p1;
            v2d e = {e4[0] + e4[2], e4[1] + e4[3]}, pp = {p4[0] + p4[2], p4[1] + p4[3]};
            double er = e[0], ei = e[1];
            double lr = EULER_GAMMA + rs->log_nu[i] + lnr;       /* gamma + ln w = lr + i th */
            v.er[i * st] = er;
            v.ei[i * st] = ei;
            v.fr[i * st] = pp[0] - (lr * er - th * ei);
            v.fi[i * st] = pp[1] - (lr * ei + th * er);
        }
    }
    for (Py_ssize_t i = i_s; i < n_nu; ++i) {
        double wr = rs->nu[i] * x, wi = rs->nu[i] * y;
        double ex = exp(wr);
        v.er[i * st] = ex * cos(wi);
        v.ei[i * st] = ex * sin(wi);
        v2d f;
        if (i < i_a) {
            f = taylor_f(wr, wi, rs->log_nu[i] + lnr, th, tab);
        } else {
            /* A&S 5.1.51: e^w E1(w) ~ sum_k (-1)^k k! / w^(k+1) */
            double m2 = wr * wr + wi * wi;
            v2d iw = {wr / m2, -wi / m2};
            f = (v2d){asym_coef[ASYMPTOTIC_TERMS - 1], 0.0};
            for (int k = ASYMPTOTIC_TERMS - 2; k >= 0; --k)
                f = (v2d){asym_coef[k], 0.0} + cmul(f, iw);
            f = cmul(f, iw);
        }
        v.fr[i * st] = f[0];
        v.fi[i * st] = f[1];
    }
    for (Py_ssize_t i = 0; i < n_nu; ++i) {
        v.gr[i * st] = v.fr[i * st] + lnr;
        v.gi[i * st] = v.fi[i * st] + th;
    }
}

static double sign_of(double x) { return (x > 0.0) - (x < 0.0); }

/* The six value arrays laid out [component][frequency][point] over n_pt points: point j's values. */
static values values_of_point(double *base, Py_ssize_t j, Py_ssize_t n_nu, Py_ssize_t n_pt)
{
    Py_ssize_t plane = n_nu * n_pt;
    values v = {base + j, base + plane + j, base + 2 * plane + j, base + 3 * plane + j, base + 4 * plane + j,
                base + 5 * plane + j, n_pt};
    return v;
}

/* Panels seen from one field point: c and kappa on the piece after the crossing (c2, k2; zero for
 * no panel), and for the panels split at the crossing the changes on the piece before it
 * (dc = c1 - c2, dk = k1 - k2) with the index of the crossing's values. */
typedef struct {
    double *c2r, *c2i, *k2r, *k2i;
} panel_geometry;

typedef struct {
    Py_ssize_t q;                          /* the panel; its crossing's values are the split's own index */
    double dcr, dci, dkr, dki;
} split_panel;

/* One row of panel integrals: out[q] = -2 Re(Delta a c) + 2 pi i conj(Delta e c) (interleaved re, im)
 * with Delta the change from node q to q + 1, c = (cr, ci) per panel (zero for no panel). */
static inline void panel_row(double *restrict out, const double *restrict ar, const double *restrict ai,
                             const double *restrict er, const double *restrict ei, const double *restrict cr,
                             const double *restrict ci, Py_ssize_t nn)
{
    for (Py_ssize_t q = 0; q < nn - 1; ++q) {
        double der = er[q + 1] - er[q], dei = ei[q + 1] - ei[q];
        double dar = ar[q + 1] - ar[q], dai = ai[q + 1] - ai[q];
        out[2 * q] = -2.0 * (dar * cr[q] - dai * ci[q]) + TWO_PI * (der * ci[q] + dei * cr[q]);
        out[2 * q + 1] = TWO_PI * (der * cr[q] - dei * ci[q]);
    }
    out[2 * (nn - 1)] = out[2 * (nn - 1) + 1] = 0.0;
}

/* One field point's rows of nu int W dl and int dW/dn dl (interleaved re, im; row i at
 * w + i * w_stride, d + i * d_stride; d NULL for no normal) from the values at the nodes and
 * crossings, laid out [component][frequency][point] with planes of n_nu nn. */
MULTIVERSION static void assemble(Py_ssize_t n_nu, Py_ssize_t nn, const double *restrict node_vals,
                                  const double *restrict star_vals, panel_geometry pg, const split_panel *sp,
                                  Py_ssize_t n_split, double *restrict w, Py_ssize_t w_stride,
                                  double *restrict d, Py_ssize_t d_stride)
{
    Py_ssize_t plane = n_nu * nn;
    const double *restrict c2r = pg.c2r, *restrict c2i = pg.c2i, *restrict k2r = pg.k2r, *restrict k2i = pg.k2i;
    for (Py_ssize_t i = 0; i < n_nu; ++i) {
        const double *restrict fr = node_vals + i * nn, *restrict fi = fr + plane, *restrict er = fi + plane;
        const double *restrict ei = er + plane, *restrict gr = ei + plane, *restrict gi = gr + plane;
        double *restrict wr = w + i * w_stride;
        panel_row(wr, gr, gi, er, ei, c2r, c2i, nn);           /* nu int W dl: with g and c */
        if (d)
            panel_row(d + i * d_stride, fr, fi, er, ei, k2r, k2i, nn);   /* int dW/dn dl: with f and kappa */
        const double *sfr = star_vals + i * nn, *sfi = sfr + plane, *ser = sfi + plane, *sei = ser + plane;
        const double *sgr = sei + plane, *sgi = sgr + plane;
        for (Py_ssize_t s = 0; s < n_split; ++s) {
            const split_panel *g = sp + s;
            Py_ssize_t q = g->q, j = s;
            double xer = ser[j] - er[q], xei = sei[j] - ei[q];
            double xgr = sgr[j] - gr[q], xgi = sgi[j] - gi[q];
            wr[2 * q] += -2.0 * (xgr * g->dcr - xgi * g->dci) + TWO_PI * (xer * g->dci + xei * g->dcr);
            wr[2 * q + 1] += TWO_PI * (xer * g->dcr - xei * g->dci);
            if (d) {
                double *dr = d + i * d_stride;
                double xfr = sfr[j] - fr[q], xfi = sfi[j] - fi[q];
                dr[2 * q] += -2.0 * (xfr * g->dkr - xfi * g->dki) + TWO_PI * (xer * g->dki + xei * g->dkr);
                dr[2 * q + 1] += TWO_PI * (xer * g->dkr - xei * g->dki);
            }
        }
    }
}

static PyObject *wave_integrals(PyObject *self, PyObject *args)
{
    Py_buffer bp, bn, bv, bnu, bnorm, bw, bd, bw0, bc;
    double d_r, d_t;
    int n_t;
    (void)self;
    int n_terms;
    if (!PyArg_ParseTuple(args, "y*y*y*y*y*w*w*y*y*ddii", &bp, &bn, &bv, &bnu, &bnorm, &bw, &bd, &bw0, &bc,
                          &d_r, &d_t, &n_t, &n_terms))
        return NULL;
    const double complex *p = bp.buf, *nodes = bn.buf, *normal = bnorm.buf;
    const unsigned char *valid = bv.buf;
    const double *nu = bnu.buf;
    double complex *w_out = bw.buf, *d_out = bd.buf;
    Py_ssize_t nf = bp.len / (Py_ssize_t)sizeof(double complex);
    Py_ssize_t nn = bn.len / (Py_ssize_t)sizeof(double complex);
    Py_ssize_t n_nu = bnu.len / (Py_ssize_t)sizeof(double);
    Py_ssize_t n_grad = bnorm.len / (Py_ssize_t)sizeof(double complex);
    taylor_table tab;
    tab.w0 = bw0.buf;
    tab.coef = bc.buf;
    tab.n_c = bw0.len / (Py_ssize_t)sizeof(double complex);
    tab.terms = n_terms;
    tab.n_t = n_t;
    tab.n_r = n_t > 0 ? (int)(tab.n_c / n_t) : 0;
    tab.d_r = d_r;
    tab.d_t = d_t;
    tab.log_r0 = log(SERIES_RADIUS);
    PyObject *result = NULL;
    int sorted = 1;
    for (Py_ssize_t i = 0; i < n_nu; ++i)
        if (!(nu[i] > 0.0) || (i > 0 && nu[i] < nu[i - 1]))
            sorted = 0;
    if (bv.len != nn || n_grad > nf || bw.len != (Py_ssize_t)sizeof(double complex) * n_nu * nf * nn
        || bd.len != (Py_ssize_t)sizeof(double complex) * n_nu * n_grad * nn || tab.n_r < 1 || tab.terms < 2
        || bc.len != (Py_ssize_t)sizeof(double complex) * tab.n_c * tab.terms
        || !(d_r > 0.0 && d_r < HUGE_VAL) || !(d_t > 0.0 && d_t < HUGE_VAL)
        || (Py_ssize_t)tab.n_r * n_t != tab.n_c || !sorted || n_nu < 1) {
        PyErr_SetString(PyExc_ValueError,
                        "wave_integrals: inconsistent buffer sizes or table, or nu not positive and ascending");
        goto done;
    }
    /* memory: the rays' coefficients; the values at the nodes and at the crossings; the panels */
    size_t n_vals = (size_t)(6 * 2 * nn * n_nu);
    double *mem = malloc(sizeof(double) * ((size_t)n_nu * (1 + 8 * SERIES_PAIRS) + n_vals));
    double *geo = malloc(sizeof(double) * (size_t)(4 * nn));
    split_panel *sp = malloc(sizeof(split_panel) * (size_t)nn);
    if (!mem || !geo || !sp) {
        free(mem);
        free(geo);
        free(sp);
        PyErr_NoMemory();
        goto done;
    }
    rays rs;
    rs.nu = nu;
    rs.n = n_nu;
    rs.log_nu = mem;
    rs.vand = (v4d *)(mem + n_nu);
    rs.hvand = rs.vand + SERIES_PAIRS * n_nu;
    double *node_vals = (double *)(rs.hvand + SERIES_PAIRS * n_nu);   /* [6][n_nu][nn] */
    double *star_vals = node_vals + 6 * nn * n_nu;        /* [6][n_nu][nn], the first n_star points */
    for (Py_ssize_t i = 0; i < n_nu; ++i) {
        rs.log_nu[i] = log(nu[i]);
        double c = 1.0;
        for (int n = 0; n < SERIES_TERMS; ++n) {
            if (n > 0)
                c *= nu[i] / n;
            double cc = c < 1e-200 ? 0.0 : c;     /* negligible terms, kept out of the subnormal range */
            double *cv = (double *)(rs.vand + i * SERIES_PAIRS + n / 2), *hv = (double *)(rs.hvand + i * SERIES_PAIRS + n / 2);
            cv[2 * (n % 2)] = cv[2 * (n % 2) + 1] = cc;
            hv[2 * (n % 2)] = hv[2 * (n % 2) + 1] = harmonic[n] * cc;
        }
    }
    panel_geometry pg = {geo, geo + nn, geo + 2 * nn, geo + 3 * nn};
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t r = 0; r < nf; ++r) {
        double yp = creal(p[r]), zp = cimag(p[r]);
        int grad = r < n_grad;
        double ny = grad ? creal(normal[r]) : 0.0, nz = grad ? cimag(normal[r]) : 0.0;
        for (Py_ssize_t q = 0; q < nn; ++q)
            point_values(zp + cimag(nodes[q]), fabs(yp - creal(nodes[q])), &rs, &tab,
                         values_of_point(node_vals, q, n_nu, nn));
        Py_ssize_t n_split = 0;
        for (Py_ssize_t q = 0; q < nn; ++q) {
            pg.c2r[q] = pg.c2i[q] = pg.k2r[q] = pg.k2i[q] = 0.0;
            if (!valid[q] || q + 1 >= nn)
                continue;
            double ay = creal(nodes[q]), az = cimag(nodes[q]);
            double by = creal(nodes[q + 1]), bz = cimag(nodes[q + 1]);
            double length = hypot(by - ay, bz - az);
            double ty = (by - ay) / length, tz = (bz - az) / length;
            double dy_a = yp - ay;
            double s1 = sign_of(dy_a), s2 = sign_of(yp - by);
            if (s1 == 0.0) s1 = s2;
            if (s2 == 0.0) s2 = s1;
            if (s1 == 0.0) s1 = 1.0;
            if (s2 == 0.0) s2 = 1.0;
            /* c = 1 / (t_z - i s t_y) = t_z + i s t_y (|t| = 1); kappa = c (n_z + i s n_y) */
            pg.c2r[q] = tz;
            pg.c2i[q] = s2 * ty;
            pg.k2r[q] = tz * nz - s2 * ty * s2 * ny;
            pg.k2i[q] = tz * s2 * ny + s2 * ty * nz;
            if (s1 != s2) {
                double c1r = tz, c1i = s1 * ty;
                split_panel *g = sp + n_split;
                g->q = q;
                g->dcr = c1r - pg.c2r[q];
                g->dci = c1i - pg.c2i[q];
                g->dkr = (c1r * nz - c1i * s1 * ny) - pg.k2r[q];
                g->dki = (c1r * s1 * ny + c1i * nz) - pg.k2i[q];
                double s_star = dy_a / ty;
                if (s_star < 0.0) s_star = 0.0;
                if (s_star > length) s_star = length;
                point_values(zp + az + s_star * tz, 0.0, &rs, &tab, values_of_point(star_vals, n_split, n_nu, nn));
                ++n_split;
            }
        }
        assemble(n_nu, nn, node_vals, star_vals, pg, sp, n_split, (double *)(w_out + r * nn), 2 * nf * nn,
                 grad ? (double *)(d_out + r * nn) : NULL, 2 * n_grad * nn);
    }
    Py_END_ALLOW_THREADS
    free(mem);
    free(geo);
    free(sp);
    Py_INCREF(Py_None);
    result = Py_None;
done:
    PyBuffer_Release(&bp);
    PyBuffer_Release(&bn);
    PyBuffer_Release(&bv);
    PyBuffer_Release(&bnu);
    PyBuffer_Release(&bnorm);
    PyBuffer_Release(&bw);
    PyBuffer_Release(&bd);
    PyBuffer_Release(&bw0);
    PyBuffer_Release(&bc);
    return result;
}

static PyMethodDef methods[] = {
    {"wave_integrals", wave_integrals, METH_VARARGS,
     "wave_integrals(p, nodes, valid, nu, normal, w_out, d_out, w0, coef, d_r, d_t, n_t, n_terms): the panel integrals "
     "of the deep-water pulsating source's wave term, written into w_out and d_out (see the C source)."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_wave_kernel",
                                    "Compiled panel integrals of the 2D pulsating source's wave term.", -1, methods};

PyMODINIT_FUNC PyInit__wave_kernel(void)
{
    harmonic[0] = 0.0;
    for (int n = 1; n < SERIES_TERMS; ++n)
        harmonic[n] = harmonic[n - 1] + 1.0 / n;
    for (int j = 0; j <= TERMS_TABLE; ++j)
        series_terms[j] = terms_for_radius(j / TERMS_PER_UNIT);
    double fact = 1.0;
    for (int k = 0; k < ASYMPTOTIC_TERMS; ++k) {
        if (k > 0)
            fact *= k;
        asym_coef[k] = (k % 2 ? -1.0 : 1.0) * fact;
    }
    PyObject *m = PyModule_Create(&module);
    if (m && PyModule_AddIntConstant(m, "SOURCE_VERSION", SOURCE_VERSION) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
