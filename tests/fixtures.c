/* fixtures.c - the reference vehicle for the unit tests. */
#include "ensure.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

char *fixture_source_text(const char *path)
{
    const char *srcdir = getenv("EVSIM_SRCDIR");
    char full[1024], *text;
    FILE *f;
    long n;

    snprintf(full, sizeof full, "%s/%s", srcdir != NULL ? srcdir : ".", path);
    f = fopen(full, "rb");
    if (f == NULL)
        fail_msg("cannot open %s", full);
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    rewind(f);
    text = malloc((size_t)n + 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    text[n] = '\0';
    fclose(f);
    return text;
}

struct sim_driver_spec fixture_lua(const char *script)
{
    struct sim_driver_spec spec = { .cls = sim_driver_class_find("lua"), .source = "t.lua",
                                    .text = script, .len = strlen(script) };

    return spec;
}

const char fixture_lua_failing[] = "function control(s)\n"
                                   "  if s.t > 10 then error('the estimator is gone') end\n"
                                   "  return 1, 0\n"
                                   "end\n";
