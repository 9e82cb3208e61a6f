/* disturb.c - the disturbances of report ch. V: road grade (constant, a profile, a hill) and wind. */
#include <math.h>

#include "sim.h"

/* The profile is linear between its points and holds its ends. */
static double profile_pct(const struct sim_environment *env, double km)
{
    const double *p = env->grade_profile;
    int n = env->grade_points / 2;

    if (n == 0)
        return 0.0;
    if (km <= p[0])
        return p[1];
    for (int i = 1; i < n; i++) {
        if (km <= p[2 * i]) {
            double f = (km - p[2 * i - 2]) / (p[2 * i] - p[2 * i - 2]);

            return p[2 * i - 1] + f * (p[2 * i + 1] - p[2 * i - 1]);
        }
    }
    return p[2 * n - 1];
}

double sim_grade_pct(const struct sim_environment *env, double km)
{
    double g = env->grade_pct + profile_pct(env, km);

    if (env->hill_length_km > 0.0 && km >= env->hill_start_km
        && km < env->hill_start_km + env->hill_length_km)
        g += env->hill_grade_pct;
    return g;
}

/* A gust rises and falls as (1 - cos) over a quarter of its period, then the
 * wind is calm until the next: repeatable, and smooth enough for a driver. */
double sim_headwind_kmh(const struct sim_environment *env, double t_s)
{
    double phase, rise;

    if (env->gust_kmh <= 0.0 || env->gust_period_s <= 0.0)
        return env->headwind_kmh;
    phase = fmod(t_s, env->gust_period_s);
    rise = 0.25 * env->gust_period_s;
    if (phase >= rise)
        return env->headwind_kmh;
    return env->headwind_kmh + env->gust_kmh * 0.5 * (1.0 - cos(2.0 * M_PI * phase / rise));
}
