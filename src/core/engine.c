/*
 * engine.c - running a vehicle over a schedule one increment at a time
 * (report ch. III): the terminal speed at which the power required and the
 * power available match, then energies, battery discharge and the record.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "battery.h"
#include "fault.h"
#include "hybrid.h"
#include "powertrain.h"
#include "schedule.h"
#include "solve.h"
#include "stage.h"
#include "transmission.h"

#define ENGINE_SCAN_KMH 0.5      /* first bracket step when the slope says nothing */
#define ENGINE_XTOL_KMH 1e-4     /* terminal speeds to within this: about 0.4 W of balance */
#define ENGINE_FTOL 1e-3         /* or the balance to within this share of the power, */
#define ENGINE_FTOL_FLOOR_W 1.0  /* of no less than this: a milliwatt at rest */
#define ENGINE_MAX_SCAN 60       /* doublings of the bracket search */
#define ENGINE_TIME_EPS 1e-9     /* s: times this close are the same moment */
#define ENGINE_MAX_TRIALS_1983 100000

struct sim {
    struct model m;
    struct sim_config base;      /* the deck as created, before any power stage */
    struct sim_schedule *sched;
    double duration;             /* of the current pass, s */
    double pass_from;            /* schedule time at which the current pass begins */
    int passes;                  /* passes to run; 0 until the battery is empty */
    double t;                    /* s since the start */
    double pass_start;           /* s at which the current pass began */
    int pass;                    /* 1-based */
    double pass_ah;              /* charge drawn when the pass began */
    double v;                    /* speed now, m/s */
    double accel_kmh_s;          /* over the last increment: where a forward search starts */
    int gear;                    /* 0-based, carried from increment to increment */
    double ah;                   /* module-referred charge drawn (Eq 51-53) */
    double v1;                   /* the pack's RC-pair voltage (docs/design.md §17.3), V */
    double df;                   /* discharge fraction now */
    double sum_dev2_dt;          /* for the RMS deviation, time-weighted */
    struct sim_totals tot;
    size_t hint;                 /* schedule segment of the last increment */
    bool following;              /* this increment follows the schedule (backward-facing) */
    bool braking;                /* in a J227a brake segment */
    double brake_t0, brake_v0, brake_t1;
    bool in_step;
    char cause[200];
    struct sim_record last;      /* the last increment's record, for sim_get_state() */
    /* The trace drive quality is judged on (docs/design.md §14). */
    double *tr_t, *tr_driven, *tr_target;
    unsigned char *tr_full;
    size_t tr_n, tr_cap;
    bool tr_keep;                /* sim_judge() asked for it */
    bool tr_failed;              /* out of memory keeping it: no quality figures */
};

/* The solver's view of an increment: a trial function and the powers of the
 * last few trials, the scale the solver judges its residual on wherever its
 * best estimate is (the newest trial, or an end of the bracket). */
struct match {
    struct pt_increment *inc;
    bool forward;
    struct pt_trial trial;       /* the trial last evaluated */
    double memo_v[4], memo_p[4];   /* speed, power balanced */
    int memo_n, memo_next;
};

static void trial_at(struct match *mt, double v1_kmh)
{
    if (mt->trial.v1_kmh == v1_kmh && mt->memo_n > 0)
        return;   /* the solver's answer is usually its last evaluation */
    if (mt->forward)
        pt_trial_forward(mt->inc, v1_kmh, &mt->trial);
    else
        pt_trial_backward(mt->inc, v1_kmh, &mt->trial);
}

/* The powers a trial balances, so that the tolerance means as much at full
 * power as at a crawl, where a few watts are as close as the fits are. */
static double trial_power_w(const struct pt_trial *t)
{
    double p = fabs(t->p_req_w), q = t->p_motor_w + t->p_engine_w;

    p = q > p ? q : p;
    return p > ENGINE_FTOL_FLOOR_W ? p : ENGINE_FTOL_FLOOR_W;
}

static double balance_at(double v1_kmh, void *params)
{
    struct match *mt = params;
    double f;

    if (mt->forward)
        pt_trial_forward(mt->inc, v1_kmh, &mt->trial);
    else
        pt_trial_backward(mt->inc, v1_kmh, &mt->trial);
    f = pt_balance(&mt->trial);
    mt->memo_v[mt->memo_next] = v1_kmh;
    mt->memo_p[mt->memo_next] = trial_power_w(&mt->trial);
    mt->memo_next = (mt->memo_next + 1) % 4;
    if (mt->memo_n < 4)
        mt->memo_n++;
    return f;
}

/* The power balanced at a speed the solver has just tried: the scale its
 * residual is judged on. */
static double power_at(double v1_kmh, void *params)
{
    const struct match *mt = params;

    for (int i = 0; i < mt->memo_n; i++) {
        if (mt->memo_v[i] == v1_kmh)
            return mt->memo_p[i];
    }
    return ENGINE_FTOL_FLOOR_W;
}

/* The root of the balance in [a, b], then the trial there.  A bracket the
 * solver cannot use (a discontinuity it cannot resolve) leaves the end at
 * which the balance is positive, where the power suffices. */
static void solve_between(struct match *mt, double a, double fa, double b, double fb)
{
    const struct solve_tol tol = { ENGINE_XTOL_KMH, ENGINE_FTOL, power_at };
    double root;
    int st = a < b ? solve_bracketed(balance_at, mt, a, fa, b, fb, &tol, &root)
                   : solve_bracketed(balance_at, mt, b, fb, a, fa, &tol, &root);

    if (st != GSL_SUCCESS) {
        if (mt->inc->status == 0 && st != GSL_EINVAL)
            mt->inc->status = st;
        root = fa > 0.0 ? a : fb > 0.0 ? b : a;
    }
    trial_at(mt, root);
}

/* The held state that the trial's own choice would give. */
static void hold_from(struct pt_increment *inc, const struct pt_trial *t, double f)
{
    inc->hold_gear = t->gear;
    inc->hold_step = t->ctl.step;   /* -1 for a stage without states */
    /* Short of power, the chopper and the engine are at their most; with
     * power to spare the engine (which only covers shortfalls) stays out. */
    inc->hold_saturated = f < 0.0;
    inc->hold_engine_off = f > 0.0;
}

static void release(struct pt_increment *inc)
{
    inc->hold_gear = -1;
    inc->hold_step = -1;
    inc->hold_saturated = false;
    inc->hold_engine_off = false;
}

/* Would the free choice at the held trial's speed be the held state?  The
 * gear by the shift rule at its average speed; the stage's state as the
 * stage judges it (a step by VSTEP's rule). */
static bool hold_consistent(struct pt_increment *inc, const struct pt_trial *t, bool came_down)
{
    const struct model *m = inc->m;

    if (!t->drawn)
        return true;
    if (m->trans->gear_for(inc, inc->gear, t->vbar_ms) != t->gear)
        return false;
    return m->stage->hold_stands(inc, t, came_down);
}

/* With the state held the balance falls monotonically with speed: find its
 * one crossing, starting at v with balance f (the held state's there).  A
 * Newton step on the road load's slope lands just past it (the motor's own
 * fall with speed is left out), so the first probe usually brackets it;
 * failing that, the step doubles. */
static void cross_held(struct match *mt, double v, double f)
{
    struct pt_increment *inc = mt->inc;
    double a = v, fa = f, b, fb;
    double slope = pt_required_slope(inc, &mt->trial);
    double step = slope > 0.0 ? fa / slope * 1.05 : ENGINE_SCAN_KMH;

    /* The held state is the one chosen at v, so its balance there stands. */
    mt->memo_v[0] = v;
    mt->memo_p[0] = trial_power_w(&mt->trial);
    mt->memo_n = 1;
    mt->memo_next = 1;
    if (fabs(step) < ENGINE_XTOL_KMH * 10.0)
        step = fa > 0.0 ? ENGINE_XTOL_KMH * 10.0 : -ENGINE_XTOL_KMH * 10.0;
    for (int k = 0;; k++) {
        b = a + step;
        if (b < 0.0)
            b = 0.0;
        fb = balance_at(b, mt);
        if (b == 0.0 && inc->v0_ms == 0.0 && fb == 0.0) {
            /* From rest, v1 = 0 is no motion at all: whether the car moves
             * is what the balance just above rest says. */
            b = ENGINE_XTOL_KMH * 10.0;
            fb = balance_at(b, mt);
            if (fb <= 0.0) {
                trial_at(mt, 0.0);
                return;
            }
        }
        if (fb == 0.0) {
            trial_at(mt, b);
            return;
        }
        if ((fb > 0.0) != (fa > 0.0))
            break;
        if (b <= ENGINE_XTOL_KMH * 10.0) {
            trial_at(mt, 0.0);   /* short of power even at rest: the car stops */
            return;
        }
        if (k >= ENGINE_MAX_SCAN || b > 1000.0) {
            trial_at(mt, b);
            return;
        }
        a = b;
        fa = fb;
        step *= 2.0;
    }
    solve_between(mt, a, fa, b, fb);
}

/* Backward-facing, the physics: the gear, the step and any saturation are
 * VSTEP's and PTRSPD's choices for the scheduled speed, held while the
 * terminal speed is found so that the balance is continuous; then, if the
 * choices at the speed found differ (the car fell far behind: another gear,
 * the current limit), they are held instead and the speed found again, until
 * the state and the speed agree. */
#define ENGINE_MAX_RECHOICE 8

static void match_backward(struct match *mt, double v_s)
{
    struct pt_increment *inc = mt->inc;
    double v = v_s, f;

    trial_at(mt, v_s);
    for (int round = 0;; round++) {
        if (!mt->trial.drawn)
            return;
        f = pt_balance(&mt->trial);
        if (fabs(f) <= ENGINE_FTOL * trial_power_w(&mt->trial))
            return;   /* met: a chopper delivers what is asked, to its solver's tolerance */
        hold_from(inc, &mt->trial, f);
        cross_held(mt, v, f);
        if (round + 1 >= ENGINE_MAX_RECHOICE || hold_consistent(inc, &mt->trial, f < 0.0))
            return;
        /* Choose again, freely, where the car actually is. */
        v = mt->trial.v1_kmh;
        release(inc);
        mt->memo_n = 0;
        mt->trial.v1_kmh = (double)NAN;
        trial_at(mt, v);
    }
}

/* Backward-facing, the 1983 listing (docs/design.md §12.3): step the terminal speed by
 * 0.5 km/h, or 0.05 km/h once the mismatch is small, up while the power
 * available exceeds the power required (until the first trial where it does
 * not) or down while it falls short. */
static void match_backward_1983(struct match *mt, double v_s)
{
    struct pt_trial *t = &mt->trial;
    double v1 = v_s;
    int moved = 0;   /* the listing's KKK: 1 raised, 2 lowered */

    for (int n = 0; n < ENGINE_MAX_TRIALS_1983; n++) {
        double avail, req, delta;

        trial_at(mt, v1);
        if (!t->drawn)
            return;
        avail = (t->p_motor_w + t->p_engine_w) / 1000.0;
        req = t->p_req_w / 1000.0;
        delta = fabs(avail - req) / mt->inc->m->test_mass_kg / v1 > 1e-4 || v1 == 0.0 ? 0.5 : 0.05;
        if (moved != 2 && avail > req) {
            v1 += delta;
            moved = 1;
            continue;
        }
        if (moved == 1 || !(avail < req))
            return;
        if (v1 == 0.0)
            return;   /* the listing would go below rest */
        v1 = v1 - delta > 0.0 ? v1 - delta : 0.0;
        moved = 2;
    }
}

/* An increment of dt from v0_ms under cmd (NULL: following the schedule),
 * from gear from_gear (0-based), on the way given, with the pack as the
 * discharge so far leaves it and the engine out until the caller engages it. */
static void increment_begin(struct sim *s, double v0_ms, double dt, int from_gear,
                            const struct sim_command *cmd, const struct roadload_way *way,
                            struct pt_increment *inc)
{
    struct model *m = &s->m;

    memset(inc, 0, sizeof *inc);
    release(inc);
    inc->m = m;
    inc->way = *way;
    inc->v0_ms = v0_ms;
    inc->dt_s = dt;
    inc->vb0 = m->battery->open_circuit_v(m, s->df);
    inc->v1_v = s->v1;
    inc->df = s->df;
    inc->ah_drawn = s->ah;
    inc->gear = from_gear;
    inc->cmd = cmd;
    if (cmd != NULL)
        inc->brake_n = fmin(fmax(cmd->brake, 0.0), 1.0) * SIM_BRAKE_MAX_G * ROADLOAD_G
                       * m->test_mass_kg;
}

/* A forward increment holds the gear the shift rule gives from from_gear at
 * the speed it starts from. */
static void hold_start_gear(struct pt_increment *inc, int from_gear)
{
    inc->hold_gear = inc->m->trans->gear_for(inc, from_gear, inc->v0_ms);   /* -1: none */
}

/* The solver's view of inc, nothing tried yet. */
static void match_begin(struct match *mt, struct pt_increment *inc)
{
    mt->inc = inc;
    mt->forward = inc->cmd != NULL;
    mt->memo_n = 0;
    mt->memo_next = 0;
    mt->trial.v1_kmh = (double)NAN;
}

/* Forward-facing from rest upward: the bracket from v = 0, where the balance
 * says whether the car moves at all, to a speed above the root. */
static void forward_from_rest(struct match *mt)
{
    double lo = 0.0, flo, hi, fhi;

    flo = balance_at(0.0, mt);
    if (flo < 0.0) {
        trial_at(mt, 0.0);   /* brakes or grade stop the car within the increment */
        return;
    }
    if (flo == 0.0) {
        /* At rest with nothing asked, or a motor that must first overcome
         * rolling resistance: look just above rest. */
        double eps = 1e-3;

        flo = balance_at(eps, mt);
        if (flo <= 0.0) {
            trial_at(mt, 0.0);
            return;
        }
        lo = eps;
    }
    hi = mt->inc->v0_ms * 3.6 + 20.0;
    for (;;) {
        fhi = balance_at(hi, mt);
        if (fhi <= 0.0)
            break;
        lo = hi;
        flo = fhi;
        if (hi > 1000.0) {
            trial_at(mt, hi);
            return;
        }
        hi = 2.0 * hi;
    }
    if (fhi == 0.0) {
        trial_at(mt, hi);
        return;
    }
    solve_between(mt, lo, flo, hi, fhi);
}

/* Forward-facing: the terminal speed at which the command's power balances
 * the road load.  The balance falls as the speed rises, so it has one
 * root; the search starts where the last increment's acceleration would
 * take the car (guess_kmh) and widens a bracket about it by doublings of
 * the change that acceleration gives, which at the dashboard's 1/8 s is a
 * bracket a few hundredths of a km/h wide: a handful of trials, where one
 * from rest to 20 km/h above the speed took nine.  Near rest, or a guess
 * below it, the search is from rest as it always was. */
#define ENGINE_WARM_MIN_KMH 0.5     /* below this the search starts from rest */
#define ENGINE_WARM_STEP_KMH 0.02   /* the smallest first widening */

static void match_forward(struct match *mt, double guess_kmh)
{
    double v0 = mt->inc->v0_ms * 3.6, g = guess_kmh, step, a, fa, b, fb, dir;

    if (!(g >= ENGINE_WARM_MIN_KMH) || v0 < ENGINE_WARM_MIN_KMH) {
        forward_from_rest(mt);
        return;
    }
    step = fmax(fabs(g - v0), ENGINE_WARM_STEP_KMH);
    fa = balance_at(g, mt);
    if (fa == 0.0) {
        trial_at(mt, g);
        return;
    }
    /* Towards the root: up while there is power to spare, down while short. */
    dir = fa > 0.0 ? 1.0 : -1.0;
    for (a = g;; a = b, fa = fb, step *= 2.0) {
        b = a + dir * step;
        if (dir < 0.0 && b <= ENGINE_WARM_MIN_KMH) {
            forward_from_rest(mt);   /* the root is near rest, or the car stops */
            return;
        }
        fb = balance_at(b, mt);
        if ((fb > 0.0) != (fa > 0.0) || fb == 0.0)
            break;
        if (b > 1000.0) {
            trial_at(mt, b);
            return;
        }
    }
    if (fb == 0.0) {
        trial_at(mt, b);
        return;
    }
    solve_between(mt, a, fa, b, fb);
}

/* Forward-facing under the increment's command as the power stage lets it
 * through (a step stage's top at most, and no step past the current limit). */
static void match_command(struct match *mt, double guess_kmh)
{
    struct pt_increment *inc = mt->inc;
    const struct sim_command *asked = inc->cmd;
    struct sim_command limited;
    bool held = inc->m->stage->command_within(inc, asked, &limited);

    inc->cmd = &limited;
    match_forward(mt, guess_kmh);
    if (held && mt->trial.drawn)
        mt->trial.ctl.current_limited = true;
    inc->cmd = asked;
}

/* The trace drive quality is judged on; out of memory it stops, and says so. */
static void trace_point(struct sim *s, double t, double driven, double target, bool full)
{
    if (!s->tr_keep || s->tr_failed)
        return;
    if (s->tr_n == s->tr_cap) {
        size_t cap = s->tr_cap ? 2 * s->tr_cap : 4096;
        double *nt = realloc(s->tr_t, cap * sizeof *nt);
        double *d = nt != NULL ? realloc(s->tr_driven, cap * sizeof *d) : NULL;
        double *g = d != NULL ? realloc(s->tr_target, cap * sizeof *g) : NULL;
        unsigned char *f = g != NULL ? realloc(s->tr_full, cap) : NULL;

        if (nt != NULL)
            s->tr_t = nt;
        if (d != NULL)
            s->tr_driven = d;
        if (g != NULL)
            s->tr_target = g;
        if (f == NULL) {
            s->tr_failed = true;
            return;
        }
        s->tr_full = f;
        s->tr_cap = cap;
    }
    s->tr_t[s->tr_n] = t;
    s->tr_driven[s->tr_n] = driven;
    s->tr_target[s->tr_n] = target;
    s->tr_full[s->tr_n] = full;
    s->tr_n++;
}

static void keep_trace(struct sim *s, const struct sim_record *r, const struct pt_trial *t)
{
    if (!s->tr_keep)
        return;   /* nothing to ask the stage for */
    /* At full available power: a limit held, or the stage at its most. */
    trace_point(s, r->t_s, r->speed_kmh, r->sched_kmh,
                r->current_limited || r->voltage_limited
                    || (t->drawn && s->m.stage->at_most(&s->m, &t->ctl)));
}

enum sim_status sim_create(const struct sim_config *cfg, const struct sim_schedule *schedule,
                           struct sim **out)
{
    struct sim *s = calloc(1, sizeof *s);
    enum sim_status st;

    if (s == NULL)
        return SIM_ENOMEM;
    st = model_build(&s->m, cfg);
    if (st != SIM_OK) {
        free(s);
        return st;
    }
    s->base = *cfg;
    s->sched = sim_schedule_clone(schedule);
    if (s->sched == NULL) {
        sim_free(s);
        return SIM_ENOMEM;
    }
    s->duration = sim_schedule_duration(s->sched);
    s->passes = cfg->schedule.repeat;
    s->pass = 1;
    s->hint = 1;
    s->tot.passes = 1;
    /* A pack may start below the top of its window (docs/design.md §17.3). */
    s->ah = s->m.battery->initial_ah(&s->m);
    s->pass_ah = s->ah;
    s->df = s->m.battery->discharge(&s->m, s->ah, 1.0, 0.0);
    *out = s;
    return SIM_OK;
}

void sim_free(struct sim *s)
{
    if (s == NULL)
        return;
    model_free(&s->m);
    sim_schedule_free(s->sched);
    free(s->tr_t);
    free(s->tr_driven);
    free(s->tr_target);
    free(s->tr_full);
    free(s);
}

/* The pack current the discharge is charged with: the physics' battery
 * current, or the listing's (the stage's reckoning of it). */
static double battery_current(const struct sim *s, const struct pt_trial *t)
{
    const struct model *m = &s->m;

    if (!t->drawn)
        return t->regen_a;
    if (!m->listing)
        return t->ctl.battery_a + t->regen_a;
    return m->stage->listing_pack_a(m, &t->ctl);
}

/* The discharge (Eq 51-52) a share f of the increment would leave, less 1. */
struct pack_end {
    const struct model *m;
    double ah, t, i_mod, dt;
};

static double past_empty(double f, void *params)
{
    const struct pack_end *p = params;

    return p->m->battery->discharge(p->m, p->ah + p->i_mod * f * p->dt / 3600.0,
                                    p->t + f * p->dt, p->i_mod)
           - 1.0;
}

/* Eq 51-53: the share of the increment the pack lasts at the module
 * current i_mod, into *share, and the discharge it leaves, into *df: the
 * whole increment's, or where the discharge would pass 100 % the share at
 * which it reaches it (and 100 %), so that the run's last increment ends
 * where the pack does and nothing is counted for charge the pack did not
 * have.  The 1983 listing runs its last increment whole.  SIM_ENUMERIC
 * (s->cause says) if the share cannot be solved for. */
static enum sim_status pack_share(struct sim *s, double i_mod, double dt, double *share,
                                  double *df)
{
    struct pack_end p = { &s->m, s->ah, s->t, i_mod, dt };
    struct solve_tol tol = { 1e-12, 0.0, NULL };
    double at_start, at_end;
    int st;

    *share = 1.0;
    *df = s->m.battery->discharge(&s->m, s->ah + i_mod * dt / 3600.0, s->t + dt, i_mod);
    if (s->m.listing || *df <= 1.0)
        return SIM_OK;
    at_end = *df - 1.0;   /* past_empty(1.0, &p) */
    *df = 1.0;
    at_start = past_empty(0.0, &p);
    if (at_start >= 0.0) {
        *share = 0.0;   /* empty at this load from its start */
        return SIM_OK;
    }
    st = solve_bracketed(past_empty, &p, 0.0, at_start, 1.0, at_end, &tol, share);
    if (st != 0) {
        snprintf(s->cause, sizeof s->cause,
                 "where the pack empties within the increment at t = %.3f s could not be solved "
                 "(%s)",
                 s->t + dt, gsl_strerror(st));
        return SIM_ENUMERIC;
    }
    return SIM_OK;
}

/* The accelerator, 0-1: the state asked of the power stage (a driver's
 * command; following the schedule, the state the stage chose for it) as a
 * share of its most, as a driver's pedal asks one (driver_ask_pedal): a
 * numbered state of their count, or a voltage of the most the stage gives. */
static double accel_share(const struct model *m, const struct pt_increment *inc,
                          const struct pt_trial *t)
{
    int steps = m->stage->steps(&m->cfg.ctl);
    double most_v = m->stage->max_motor_v(m, inc->vb0);

    if (inc->cmd != NULL && steps > 0)
        return fmin(fmax((double)inc->cmd->step / steps, 0.0), 1.0);
    if (inc->cmd != NULL)
        return most_v > 0.0 ? fmin(fmax(inc->cmd->motor_v / most_v, 0.0), 1.0) : 0.0;
    if (!t->drawn)
        return 0.0;
    if (steps > 0)
        return fmin((double)(t->ctl.step + 1) / steps, 1.0);
    return most_v > 0.0 ? fmin(t->ctl.motor.v / most_v, 1.0) : 0.0;
}

/* Energies, discharge and the record of the accepted trial.  SIM_OK, or
 * SIM_ENUMERIC with nothing counted. */
static enum sim_status account(struct sim *s, const struct pt_increment *inc,
                               const struct pt_trial *t, double sched_kmh, enum sim_phase phase,
                               struct sim_record *r)
{
    struct model *m = &s->m;
    const struct sim_config *c = &m->cfg;
    double i_b = battery_current(s, t), dev, share, df, dt, h, v1_kmh, vbar_ms, i_aux = 0.0;
    double i_mod;
    enum sim_status st;

    if (m->aux_w > 0.0) {
        /* docs/design.md §17.6: the auxiliaries draw their power from the
         * terminals with the drive; the pack's current is the whole load's. */
        double p_w = (t->drawn ? t->ctl.battery_w : 0.0) + t->regen_pack_w;

        i_aux = pack_current_for_power(inc->vb0, inc->v1_v, m->pack_r0_ohm, p_w + m->aux_w, NULL)
                - i_b;
        i_b += i_aux;
    }
    i_mod = m->battery->reckoned_a(m, i_b);
    st = pack_share(s, i_mod, inc->dt_s, &share, &df);
    if (st != SIM_OK)
        return st;
    dt = share * inc->dt_s;
    h = dt / 3.6e6;   /* W * s to kWh */
    /* The speed where the increment ends: its end, or as far as the pack went. */
    v1_kmh = share < 1.0 ? s->v * 3.6 + share * (t->v1_kmh - s->v * 3.6) : t->v1_kmh;
    vbar_ms = share < 1.0 ? 0.5 * (s->v + v1_kmh / 3.6) : t->vbar_ms;
    memset(r, 0, sizeof *r);
    s->tot.distance_km += vbar_ms * dt / 1000.0;
    s->tot.regen_kwh += t->regen_w * h;
    if (i_aux != 0.0) {
        s->tot.aux_kwh += m->aux_w * h;
        s->tot.battery_kwh += m->aux_w * h;
        s->tot.battery_chemical_kwh += inc->vb0 * i_aux * h;
        s->tot.battery_loss_kwh += (inc->vb0 * i_aux - m->aux_w) * h;
    }
    if (t->regen_a != 0.0) {
        /* Regeneration (docs/design.md §17.5): what the pack takes at its
         * terminals, what it stores, and the pack's loss between them. */
        s->tot.regen_pack_kwh -= t->regen_pack_w * h;
        s->tot.battery_kwh += t->regen_pack_w * h;
        s->tot.motor_input_kwh -= t->regen_ac_w * h;
        s->tot.controller_loss_kwh += (t->regen_ac_w + t->regen_pack_w) * h;
        if (t->drawn)
            s->tot.battery_loss_kwh -= t->regen_pack_w * h;   /* the drawn point's is below */
        else {
            s->tot.battery_chemical_kwh += inc->vb0 * i_b * h;
            s->tot.battery_loss_kwh += (inc->vb0 * i_b - t->regen_pack_w) * h;
        }
    }
    if (t->drawn) {
        double pack_w, stage_w;

        s->tot.motor_kwh += t->p_motor_w * h;
        s->tot.engine_kwh += t->p_engine_w * h;
        s->tot.motor_input_kwh += t->ctl.motor.p_in_w * h;
        s->tot.battery_kwh += t->ctl.battery_w * h;
        s->tot.battery_chemical_kwh += inc->vb0 * i_b * h;
        m->stage->losses_w(m, &t->ctl, i_b, &pack_w, &stage_w);
        s->tot.battery_loss_kwh += pack_w * h;
        s->tot.controller_loss_kwh += stage_w * h;
    }
    /* Eq 51-53: the discharge with load history, in module terms; where the
     * pack ran out within the increment, exactly empty. */
    s->ah += i_mod * dt / 3600.0;
    if (m->pack_tau_s > 0.0)
        s->v1 = pack_rc_after(s->v1, i_b, m->pack_r1_ohm, m->pack_tau_s, dt);
    s->t += dt;
    s->df = df;
    s->accel_kmh_s = dt > 0.0 ? (v1_kmh - s->v * 3.6) / dt : 0.0;
    s->v = v1_kmh / 3.6;
    if (t->gear >= 0)
        s->gear = t->gear;

    if (phase == SIM_PHASE_COAST && s->following)
        sched_kmh = v1_kmh;   /* following, a coast has no speed of its own */
    dev = v1_kmh - sched_kmh;
    s->sum_dev2_dt += dev * dev * dt;
    if (fabs(dev) > s->tot.max_deviation_kmh)
        s->tot.max_deviation_kmh = fabs(dev);
    if (-dev > s->tot.max_behind_kmh)
        s->tot.max_behind_kmh = -dev;
    s->tot.increments++;

    r->t_s = s->t;
    r->sched_kmh = sched_kmh;
    r->speed_kmh = v1_kmh;
    r->deviation_kmh = dev;
    r->f_roll_n = t->rl.rolling_n;
    r->f_air_n = t->rl.drag_n;
    r->f_accel_n = t->rl.accel_n;
    r->wheel_kw = t->rl.power_w / 1000.0;
    /* Generating, the motor's shaft power is what it takes from the wheels. */
    r->motor_kw = t->regen_shaft_w > 0.0 ? (t->drawn ? t->p_motor_w : 0.0) / 1000.0
                                               - t->regen_shaft_w / 1000.0
                  : t->drawn                ? t->p_motor_w / 1000.0
                                            : 0.0;
    r->engine_kw = t->p_engine_w / 1000.0;
    r->regen_kw = t->regen_w / 1000.0;
    r->gear = t->gear + 1;
    r->motor_rpm = t->vbar_ms > 0.0 || t->gear < 0 ? t->rpm : 0.0;
    /* The listing engages the engine at the terminal speed (MSH = MS HR). */
    r->engine_engaged = c->hybrid.present && (m->listing && inc->cmd == NULL
                                                  ? v1_kmh >= c->hybrid.engage_kmh
                                                  : inc->engaged);
    r->engine_rpm = r->engine_engaged ? hybrid_engine_rpm(t->rpm, c->hybrid.speed_ratio) : 0.0;
    r->step = t->drawn ? t->ctl.step + 1 : 0;   /* a stage without states: -1 + 1 */
    r->motor_v = t->drawn ? t->ctl.motor.v : 0.0;
    r->armature_a = t->drawn ? t->ctl.motor.i_a : 0.0;
    r->battery_a = i_b;
    r->battery_kw = ((t->drawn ? t->ctl.battery_w : 0.0) + t->regen_pack_w
                     + (i_aux != 0.0 ? m->aux_w : 0.0))
                    / 1000.0;
    r->battery_v = i_b != 0.0 && (t->drawn || t->regen_a != 0.0 || i_aux != 0.0)
                       ? ((t->drawn ? t->ctl.battery_w : 0.0) + t->regen_pack_w
                          + (i_aux != 0.0 ? m->aux_w : 0.0))
                             / i_b
                       : inc->vb0;
    r->regen_pack_kw = -t->regen_pack_w / 1000.0;
    r->discharge_pct = 100.0 * s->df;
    r->charge_ah = s->ah;
    r->current_limited = t->drawn && t->ctl.current_limited;
    r->voltage_limited = t->drawn && t->ctl.voltage_limited;
    r->accel = accel_share(m, inc, t);
    r->brake = inc->brake_n / (SIM_BRAKE_MAX_G * ROADLOAD_G * m->test_mass_kg);
    r->fuel_l_h = hybrid_fuel_l(r->engine_kw, c->hybrid.fuel_l_per_kwh);   /* a kW for an hour */
    r->phase = phase;
    r->pass = s->pass;
    s->last = *r;
    keep_trace(s, r, t);
    return SIM_OK;
}

/* After an increment: the end of a pass, of the run, or of the battery. */
static void advance(struct sim *s)
{
    double pass_end = s->pass_start + s->duration;

    if (s->df >= 1.0) {
        s->tot.end = SIM_END_BATTERY;
        return;
    }
    if (s->t < pass_end - ENGINE_TIME_EPS)
        return;
    if (s->passes != 0 && s->pass >= s->passes)
        s->tot.end = SIM_END_SCHEDULE;
    else if (s->passes == 0 && s->ah <= s->pass_ah)
        s->tot.end = SIM_END_NO_DRAIN;
    else if (s->pass >= SIM_MAX_PASSES)
        s->tot.end = SIM_END_PASS_LIMIT;
    else {
        s->pass++;
        s->tot.passes = s->pass;
        s->pass_start = pass_end;
        s->pass_from = s->sched->repeat_from_s;
        s->duration = sim_schedule_duration(s->sched) - s->pass_from;
        s->pass_ah = s->ah;
        s->hint = 1;
        s->braking = false;
    }
}

enum sim_status sim_step(struct sim *s, double dt, const struct sim_command *cmd,
                         struct sim_record *out)
{
    static const struct sim_command coast = { 0, 0.0, 0.0, 0 };
    struct model *m = &s->m;
    const struct sim_config *c = &m->cfg;
    struct pt_increment inc;
    struct match mt;
    double tau, sched_kmh, grade, pass_end = s->pass_start + s->duration;
    struct roadload_way way;
    size_t seg;
    enum sim_phase phase;
    enum sim_status st;

    SIM_ASSERT(!s->in_step);
    SIM_ASSERT(dt > 0.0 && isfinite(dt));
    if (s->tot.end != SIM_RUNNING)
        return SIM_EFINISHED;
    s->in_step = true;
    /* An increment never straddles the end of a pass. */
    if (s->t + dt > pass_end - ENGINE_TIME_EPS)
        dt = pass_end - s->t;
    tau = s->pass_from + s->t + dt - s->pass_start;
    seg = sched_segment(s->sched, tau, &s->hint);
    phase = (enum sim_phase)s->sched->phase[seg];
    sched_kmh = sched_speed_at(s->sched, tau, &s->hint);

    /* Report ch. V's disturbances: the grade where the car is, the wind now;
     * the grade enters Eq 3 through C_R* (ch. II). */
    grade = sim_grade_pct(&c->env, s->tot.distance_km);
    way.sin_slope = grade != 0.0 ? sin(atan(grade / 100.0)) : 0.0;
    way.headwind_ms = sim_headwind_kmh(&c->env, s->t + 0.5 * dt) / 3.6;
    increment_begin(s, s->v, dt, s->gear, cmd, &way, &inc);
    /* The physics engages the engine for the increment from the speed at its
     * start; the driver may hold the clutch in or out. */
    inc.engaged = c->hybrid.present && s->v * 3.6 >= c->hybrid.engage_kmh;
    if (cmd != NULL && c->hybrid.present && cmd->clutch >= 0)
        inc.engaged = cmd->clutch == 1;
    s->following = cmd == NULL;
    if (cmd == NULL && phase == SIM_PHASE_COAST) {
        inc.cmd = &coast;
        inc.engaged = false;
    }
    match_begin(&mt, &inc);
    if (phase != SIM_PHASE_BRAKE)
        s->braking = false;
    if (mt.forward) {
        hold_start_gear(&inc, s->gear);
        match_command(&mt, s->v * 3.6 + s->accel_kmh_s * dt);
    } else {
        double target = sched_kmh;

        if (phase == SIM_PHASE_BRAKE) {
            /* J227a: brake at a constant rate from the speed the coast left
             * to rest at the end of the segment. */
            if (!s->braking) {
                s->braking = true;
                s->brake_t0 = s->t;
                s->brake_v0 = s->v * 3.6;
                s->brake_t1 = s->pass_start + s->sched->t[seg] - s->pass_from;
            }
            target = s->brake_v0 * (s->brake_t1 - (s->t + dt)) / (s->brake_t1 - s->brake_t0);
            if (target < 0.0)
                target = 0.0;
            sched_kmh = target;
        }
        if (m->listing)
            match_backward_1983(&mt, target);
        else
            match_backward(&mt, target);
    }
    if (inc.status != 0 || !isfinite(mt.trial.v1_kmh) || !isfinite(pt_balance(&mt.trial))) {
        snprintf(s->cause, sizeof s->cause,
                 "the power balance at t = %.3f s could not be solved (%s)", s->t + dt,
                 inc.status != 0 ? gsl_strerror(inc.status) : "not a number");
        s->in_step = false;
        return SIM_ENUMERIC;
    }
    st = account(s, &inc, &mt.trial, sched_kmh, phase, out);
    if (st == SIM_OK)
        advance(s);
    s->in_step = false;
    return st;
}

enum sim_status sim_probe_accel(struct sim *s, double v_kmh, const struct sim_command *cmd,
                                double dt, double *accel_kmh_s)
{
    struct pt_increment inc;
    struct match mt;

    SIM_ASSERT(!s->in_step);
    SIM_ASSERT(dt > 0.0 && v_kmh >= 0.0 && isfinite(v_kmh));
    /* From first gear up, as the shift rule takes a car to that speed, on a
     * level road in still air. */
    increment_begin(s, v_kmh / 3.6, dt, 0, cmd, &roadload_level, &inc);
    hold_start_gear(&inc, 0);
    match_begin(&mt, &inc);
    match_command(&mt, (double)NAN);   /* from rest: a table is the same whatever came before */
    if (inc.status != 0 || !isfinite(mt.trial.v1_kmh)) {
        snprintf(s->cause, sizeof s->cause,
                 "the power balance from %.1f km/h could not be solved (%s)", v_kmh,
                 inc.status != 0 ? gsl_strerror(inc.status) : "not a number");
        return SIM_ENUMERIC;
    }
    *accel_kmh_s = (mt.trial.v1_kmh - v_kmh) / dt;
    return SIM_OK;
}

bool sim_finished(const struct sim *s)
{
    return s->tot.end != SIM_RUNNING;
}

void sim_get_totals(const struct sim *s, struct sim_totals *out)
{
    const struct sim_config *c = &s->m.cfg;
    double kwh;

    *out = s->tot;
    out->time_s = s->t;
    out->ah = s->ah;
    out->discharge_pct = 100.0 * s->df;
    out->end_speed_kmh = s->v * 3.6;
    out->rms_deviation_kmh = s->t > 0.0 ? sqrt(s->sum_dev2_dt / s->t) : 0.0;
    out->fuel_l = hybrid_fuel_l(s->tot.engine_kwh, c->hybrid.fuel_l_per_kwh);
    /* docs/design.md §8: mains energy is battery energy / 0.6 (70 % battery, 85 %
     * charger); the 1983 listing charged the motor's output instead. */
    out->cost_from_motor = s->m.listing;
    /* docs/design.md §17.6: what the wall gives to put back what the cells
     * gave, through the charger (its efficiency counts the cells' own
     * charging loss at a charger's current). */
    out->wall_kwh = s->tot.battery_chemical_kwh / (c->battery.charger_eff_pct / 100.0);
    out->reports_wall = s->m.battery->reports_wall;
    kwh = s->m.listing ? s->tot.motor_kwh : s->tot.battery_kwh;
    out->electric_cost = kwh / 0.6 * c->env.electricity_cost_per_kwh;
    out->fuel_cost = out->fuel_l * c->env.fuel_cost_per_litre;
    out->electric_cost_per_km = out->distance_km > 0.0 ? out->electric_cost / out->distance_km : 0.0;
    out->fuel_cost_per_km = out->distance_km > 0.0 ? out->fuel_cost / out->distance_km : 0.0;
}

double sim_time(const struct sim *s)
{
    return s->t;
}

double sim_speed_kmh(const struct sim *s)
{
    return s->v * 3.6;
}

const struct sim_schedule *sim_get_schedule(const struct sim *s)
{
    return s->sched;
}

const char *sim_cause(const struct sim *s)
{
    return s->cause;
}

const struct sim_config *sim_get_config(const struct sim *s)
{
    return &s->m.cfg;
}

double sim_test_mass_kg(const struct sim *s)
{
    return s->m.test_mass_kg;
}

void sim_get_state(const struct sim *s, struct sim_state *out)
{
    const struct model *m = &s->m;
    double vb0 = m->battery->open_circuit_v(m, s->df);

    memset(out, 0, sizeof *out);
    out->t_s = s->t;
    out->speed_kmh = s->v * 3.6;
    out->motor_v = s->last.motor_v;
    out->armature_a = s->last.armature_a;
    out->motor_rpm = s->last.motor_rpm;
    out->step = s->last.step;
    out->gear = m->trans->gear_shown(s->gear);
    out->pack_v = vb0;
    out->motor_v_max = m->stage->max_motor_v(m, vb0);
    out->discharge_pct = 100.0 * s->df;
    out->distance_km = s->tot.distance_km;
    out->limited = s->last.current_limited || s->last.voltage_limited;
}

/* The road-load force of Eq 1-5 on the level at a speed, for J2951. */
static double level_road_n(const void *ctx, double v_ms)
{
    const struct model *m = ctx;

    return roadload_rolling_n(&m->road, &roadload_level, v_ms)
           + roadload_drag_n(&m->road, &roadload_level, v_ms);
}

enum sim_status sim_set_power_stage(struct sim *s, int states)
{
    struct sim_config c;
    struct model m;
    enum sim_status st;

    SIM_ASSERT(!s->in_step);
    st = sim_config_power_stage(&s->base, states, &c);
    if (st != SIM_OK)
        return st;
    st = model_build(&m, &c);
    if (st != SIM_OK)
        return st;
    /* The state of the car (speed, gear, charge, totals) is the sim's own,
     * not the model's: it carries over unchanged. */
    model_free(&s->m);
    s->m = m;
    return SIM_OK;
}

void sim_judge(struct sim *s)
{
    SIM_ASSERT(s->t == 0.0 && !s->tr_keep);
    s->tr_keep = true;
    trace_point(s, 0.0, 0.0, sim_schedule_speed_kmh(s->sched, 0.0), false);
}

enum sim_status sim_get_quality(const struct sim *s, struct sim_quality *out)
{
    SIM_ASSERT(s->tr_keep);
    memset(out, 0, sizeof *out);
    if (s->tr_failed)
        return SIM_ENOMEM;
    if (s->tr_n == 0)
        return SIM_OK;
    sim_tolerance(s->tr_t, s->tr_driven, s->tr_target, s->tr_full, s->tr_n, &out->violations,
                  &out->violation_s, &out->excused_s, &out->excused_kmh);
    {
        struct sim_quality j;
        enum sim_status st = sim_j2951(s->tr_t, s->tr_driven, s->tr_target, s->tr_n,
                                       s->m.test_mass_kg, level_road_n, &s->m, &j);

        if (st != SIM_OK)
            return st;
        out->er = j.er;
        out->dr = j.dr;
        out->eer = j.eer;
        out->ascr = j.ascr;
        out->iwr = j.iwr;
        out->rmsse_kmh = j.rmsse_kmh;
    }
    return SIM_OK;
}
