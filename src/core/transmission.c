/* transmission.c - axle, gearbox and CVT efficiency, gear choice (report ch. II, Eq 22-26). */
#include <math.h>

#include "transmission.h"

int sim_transmission_gears(const struct sim_config *cfg)
{
    return cfg->trans.kind->ops->gears(&cfg->trans);
}

/* Hold v in [lo, hi]; a NaN passes through so that the caller sees it. */
static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* Eq 23: eta_A = 95.8 - (0.01217 PSPD^2 + 0.8879 PSPD + 4.261) / |PP|, the
 * least-squares fit of Fig 2.  The numerator is the speed-dependent drag. */
double trans_axle_eff_pct(double pspd, double pp)
{
    double app = fabs(pp);

    if (app == 0.0)
        return TRANS_EFF_FLOOR_PCT;
    return clamp(95.8 - (0.01217 * pspd * pspd + 0.8879 * pspd + 4.261) / app,
                 TRANS_EFF_FLOOR_PCT, TRANS_EFF_CEILING_PCT);
}

/* Eq 24-25: 1:1 is the most efficient ratio; 99 % there, 94.5 % at 2.55:1. */
double trans_gear_factor(double gear_ratio, bool listing_overdrive)
{
    if (gear_ratio >= 1.0)
        return exp(-0.03 * (gear_ratio - 1.0));
    if (listing_overdrive)
        return exp(0.03 * (1.0 - 1.0 / gear_ratio));
    return exp(-0.03 * (1.0 - gear_ratio));
}

/* Eq 26: eta_T = factor (99 - (0.00405 PSPD_T^2 - 0.1849 PSPD_T + 1.565) / |PP|). */
double trans_gearbox_eff_pct(double factor, double pspd_t, double pp)
{
    double app = fabs(pp);
    double ceiling = 99.0 * factor;

    if (app == 0.0)
        return TRANS_EFF_FLOOR_PCT;
    return clamp(factor * (99.0 - (0.00405 * pspd_t * pspd_t - 0.1849 * pspd_t + 1.565) / app),
                 TRANS_EFF_FLOOR_PCT, ceiling);
}

/* TRASEFF: the CVT has no fit (ch. II); its measured map is looked up. */
double trans_cvt_eff_pct(struct interp_table *map, double speed_ratio, double pp,
                         enum interp_edges edges)
{
    return clamp(interp_table_eval(map, speed_ratio, fabs(pp), edges), TRANS_EFF_FLOOR_PCT,
                 TRANS_EFF_CEILING_PCT);
}

double trans_motor_rpm(double v_ms, double radius_m, double axle_ratio, double gear_ratio)
{
    return v_ms * TRANS_RPM_PER_RAD_S / radius_m * axle_ratio * gear_ratio;
}

/* PTRSPD's shift rule, evaluated at the increment's average speed. */
int trans_select_gear(const double *ratios, int top, int current, double v_ms,
                      double radius_m, double axle_ratio, double upshift_rpm,
                      double downshift_rpm)
{
    int k = current > top ? top : current;
    int start = k;

    while (k < top && trans_motor_rpm(v_ms, radius_m, axle_ratio, ratios[k]) > upshift_rpm)
        k++;
    if (k != start)
        return k;
    while (k > 0 && trans_motor_rpm(v_ms, radius_m, axle_ratio, ratios[k]) < downshift_rpm)
        k--;
    return k;
}
