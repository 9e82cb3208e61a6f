/* fixtures.c - the reference vehicle for the unit tests. */
#include "ensure.h"

#include <gsl/gsl_errno.h>

#include "fixtures.h"

void fixture_config(const char *name, struct sim_config *cfg)
{
    const struct sim_builtin *b = sim_builtin_find(name);
    struct sim_diags diags = { .file = "fixture" };

    gsl_set_error_handler_off();
    assert_non_null(b);
    sim_config_default(cfg);
    if (sim_deck_parse(b->text, b->len, cfg, &diags) != SIM_OK) {
        char line[600];

        sim_diag_format(&diags, 0, line, sizeof line);
        fail_msg("%s does not parse: %s", name, line);
    }
}

void fixture_model(const char *name, enum sim_compat compat, struct model *m)
{
    struct sim_config cfg;

    fixture_config(name, &cfg);
    cfg.program.compat = compat;
    assert_int_equal(model_build(m, &cfg), SIM_OK);
}
