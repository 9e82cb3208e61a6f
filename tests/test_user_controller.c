/* test_user_controller.c - controllers of the user's own, by their parts:
 * what a Lua script sees and how its answer is met, the program protocol
 * against a host of the test's own (no processes), the replies it refuses,
 * and a command split as a shell splits it. */
#include "driver.h"
#include "ensure.h"
#include "fixtures.h"
#include "program.h"
#include "sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#define LUA sim_driver_class_find("lua")
#define EXEC sim_driver_class_find("exec")

struct rig {
    struct sim_config cfg;
    struct sim_schedule *sched;
    struct sim *sim;
};

static void rig_open(struct rig *r, const char *deck)
{
    struct sim_diags d = { .file = "t" };

    fixture_config(deck, &r->cfg);
    r->cfg.schedule.cycle = SIM_CYCLE_UDDS;
    assert_int_equal(sim_schedule_make(&r->cfg.schedule, SIM_COMPAT_DEFAULT, &r->sched, &d),
                     SIM_OK);
    assert_int_equal(sim_create(&r->cfg, r->sched, &r->sim), SIM_OK);
}

static void rig_close(struct rig *r)
{
    sim_free(r->sim);
    sim_schedule_free(r->sched);
}

static struct sim_driver_spec lua_spec(const char *text)
{
    struct sim_driver_spec spec = { .cls = LUA, .source = "t.lua", .text = text };

    spec.len = strlen(text);
    return spec;
}

/* The table s holds every field, by name and unit, as the state says:
 * the script checks them itself and fails at its line if one is off. */
static void lua_sees_the_state(void **state)
{
    static const char script[] =
        "function control(s)\n"
        "  if s.t > 0 then return 1, 0 end\n"
        "  assert(s.t == 0 and s.dt == 0.125, 'time')\n"
        "  assert(s.speed_kmh == 0 and s.schedule_kmh == 0, 'speeds')\n"
        "  assert(math.abs(s.schedule_at(25) - 14.3 * 1.609344) < 1e-9, 'schedule_at')\n"
        "  assert(s:schedule_at(25) == s.schedule_at(25), 'called with a colon')\n"
        "  assert(s.max_armature_a == 400 and s.steps == 5 and s.step == 0, 'stage')\n"
        "  assert(s.gear == 1 and s.battery_left_pct == 100 and s.limited == false, 'car')\n"
        "  assert(math.abs(s.pack_v - 73.1) < 0.05 and s.grade_pct == 0, 'pack, road')\n"
        "  assert(s.brake_g == 0.7 and s.distance_km == 0 and s.accel_kmh_s == 0, 'rest')\n"
        "  return 1, 0\n"
        "end\n";
    struct rig r;
    struct sim_driver_spec spec = lua_spec(script);
    struct sim_driver *d;
    struct sim_driver_fault fault;
    struct sim_command cmd;
    struct sim_record rec;

    (void)state;
    rig_open(&r, "testbed.deck");
    assert_int_equal(sim_driver_create(&spec, r.sim, SIM_STAGE_DECK, &d, &fault), SIM_OK);
    /* A full accelerator is the stage's top step, as the operator's pedal,
     * once the contactors' dwell from the start (0.5 s) lets them switch. */
    for (int i = 0; i <= 4; i++) {
        if (sim_driver_command(d, r.sim, &cmd) != SIM_OK)
            fail_msg("%s", sim_driver_fault(d)->text);
        assert_int_equal(cmd.step, i < 4 ? 0 : 5);
        assert_int_equal(sim_step(r.sim, 0.125, &cmd, &rec), SIM_OK);
    }
    ENSURE_NEAR(cmd.brake, 0.0, 0.0);
    assert_string_equal(sim_driver_name(d), "lua t.lua");
    sim_driver_free(d);
    rig_close(&r);
}

/* sample_hz sets the sample rate; init(deck) sees the vehicle; a global
 * keeps its value from sample to sample. */
static void lua_rate_and_state(void **state)
{
    static const char script[] =
        "sample_hz = 2\n"
        "calls = 0\n"
        "function init(deck)\n"
        "  assert(math.abs(deck.test_mass_kg - 1268.5) < 0.1 and deck.steps == 0)\n"
        "  assert(#deck.step_fractions == 0 and deck.schedule == 'udds')\n"
        "  assert(deck.max_armature_a == 400 and deck.motor_v_max > 60)\n"
        "end\n"
        "function control(s) calls = calls + 1; return calls / 10, 0 end\n";
    struct rig r;
    struct sim_driver_spec spec = lua_spec(script);
    struct sim_driver *d;
    struct sim_driver_fault fault;
    struct sim_command cmd;
    struct sim_record rec;
    int changes = 0;
    double last_v = -1.0;

    (void)state;
    rig_open(&r, "testbed-chopper.deck");
    if (sim_driver_create(&spec, r.sim, SIM_STAGE_DECK, &d, &fault) != SIM_OK)
        fail_msg("%s", fault.text);
    ENSURE_NEAR(sim_driver_sample_hz(d), 2.0, 1e-12);
    /* 2 s at 1/8 s: four samples, each a tenth more of the chopper's most. */
    for (int i = 0; i < 16; i++) {
        struct sim_state st;

        sim_get_state(r.sim, &st);
        assert_int_equal(sim_driver_command(d, r.sim, &cmd), SIM_OK);
        if (cmd.motor_v != last_v) {
            changes++;
            ENSURE_NEAR(cmd.motor_v, changes / 10.0 * st.motor_v_max, 1e-9);
            last_v = cmd.motor_v;
        }
        assert_int_equal(sim_step(r.sim, 0.125, &cmd, &rec), SIM_OK);
    }
    assert_int_equal(changes, 4);
    sim_driver_free(d);
    rig_close(&r);
}

/* Its answer is held to 0-1; a brake left out is none; asking both is met
 * as every driver's is: the brake takes the chopper off. */
static void lua_answers(void **state)
{
    static const struct {
        const char *ret;
        double motor_share, brake;
    } cases[] = {
        { "return 2, -1", 1.0, 0.0 },
        { "return 0.5", 0.5, 0.0 },
        { "return 0.5, 0.25", 0.0, 0.25 },
    };
    char script[200];

    (void)state;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        struct rig r;
        struct sim_driver_spec spec;
        struct sim_driver *d;
        struct sim_command cmd;
        struct sim_state st;

        snprintf(script, sizeof script, "function control(s) %s end\n", cases[i].ret);
        spec = lua_spec(script);
        rig_open(&r, "testbed-chopper.deck");
        assert_int_equal(sim_driver_create(&spec, r.sim, SIM_STAGE_DECK, &d, NULL), SIM_OK);
        sim_get_state(r.sim, &st);
        assert_int_equal(sim_driver_command(d, r.sim, &cmd), SIM_OK);
        ENSURE_NEAR(cmd.motor_v, cases[i].motor_share * st.motor_v_max, 1e-9);
        ENSURE_NEAR(cmd.brake, cases[i].brake, 0.0);
        sim_driver_free(d);
        rig_close(&r);
    }
}

/* A host of the test's own: it keeps what it was asked and answers from a
 * list, then says the program has gone. */
struct fake {
    const char *const *replies;
    int next, started, stopped;
    char asked[4096];
    int told;                        /* lines that asked no answer */
    char first[4096];                /* the first of them */
};

static int fake_start(void *ctx, const char *command, void **link, char *why, size_t n)
{
    struct fake *f = ctx;

    (void)why;
    (void)n;
    assert_string_equal(command, "./mine --gain 2");
    f->started++;
    *link = f;
    return 0;
}

static int fake_ask(void *ctx, void *link, const char *line, char *reply, size_t n, char *why,
                    size_t why_n)
{
    struct fake *f = ctx;

    assert_ptr_equal(link, f);
    if (reply == NULL) {
        if (f->told++ == 0)
            snprintf(f->first, sizeof f->first, "%s", line);
        return 0;
    }
    snprintf(f->asked, sizeof f->asked, "%s", line);
    if (f->replies[f->next] == NULL) {
        snprintf(why, why_n, "it exited with status 0");
        return -1;
    }
    snprintf(reply, n, "%s", f->replies[f->next++]);
    return 0;
}

static void fake_stop(void *ctx, void *link)
{
    struct fake *f = ctx;

    (void)link;
    f->stopped++;
}

static enum sim_status exec_once(struct fake *f, struct sim_command *cmd,
                                 struct sim_driver_fault *fault)
{
    struct sim_driver_host host = { f, fake_start, fake_ask, fake_stop, NULL };
    struct sim_driver_spec spec = { .cls = EXEC, .source = "./mine --gain 2", .host = &host };
    struct rig r;
    struct sim_driver *d;
    enum sim_status st;

    rig_open(&r, "testbed-chopper.deck");
    assert_int_equal(sim_driver_create(&spec, r.sim, SIM_STAGE_DECK, &d, NULL), SIM_OK);
    st = sim_driver_command(d, r.sim, cmd);
    *fault = *sim_driver_fault(d);
    sim_driver_free(d);
    rig_close(&r);
    return st;
}

/* The request is one JSON object with every field and ahead_kmh; a reply
 * is read as JSON: whitespace, members in any order, members it does not
 * know, the brake left out. */
static void exec_protocol(void **state)
{
    static const char *const good[] = {
        "{\"accel\": 0.5, \"brake\": 0}",
        " { \"brake\" : 0 , \"note\": [1, {\"x\": null}, \"a\\\"b\"], \"accel\":5e-1 } ",
        "{\"accel\": 0.5}",
        "{\"acc\\u0065l\": 0.5, \"brake\": 0.0}",
        NULL,
    };
    char ahead[200];

    (void)state;
    for (int i = 0; good[i] != NULL; i++) {
        const char *const one[] = { good[i], NULL };
        struct fake f = { one, 0, 0, 0, "", 0, "" };
        struct sim_command cmd;
        struct sim_driver_fault fault;

        if (exec_once(&f, &cmd, &fault) != SIM_OK)
            fail_msg("'%s' refused: %s", good[i], fault.text);
        assert_true(cmd.motor_v > 0.0);
        ENSURE_NEAR(cmd.brake, 0.0, 0.0);
        assert_int_equal(f.started, 1);
        assert_int_equal(f.stopped, 1);
        for (int k = 0; k < DRIVER_VIEW_FIELDS; k++) {
            char key[64];

            snprintf(key, sizeof key, "\"%s\": ", driver_view_fields[k].name);
            if (strstr(f.asked, key) == NULL)
                fail_msg("the request lacks %s: %s", key, f.asked);
        }
        assert_true(f.asked[0] == '{' && f.asked[strlen(f.asked) - 1] == '}');
        assert_non_null(strstr(f.asked, "\"limited\": false"));
        /* Before the first sample, once, the vehicle, asking no answer. */
        assert_int_equal(f.told, 1);
        assert_true(strncmp(f.first, "{\"type\": \"init\", \"test_mass_kg\": ",
                            strlen("{\"type\": \"init\", \"test_mass_kg\": "))
                    == 0);
        assert_non_null(strstr(f.first, "\"max_speed_kmh\": 112, \"top_speed_kmh\": 88."));
        assert_non_null(strstr(f.first, "\"steps\": 0, \"step_fractions\": [], "));
        assert_non_null(strstr(f.first, "\"schedule\": \"udds\", \"schedule_s\": 1369, \"dt\": 0.125}"));
    }
    /* The FUDS at rest for its first 20 s, then rising. */
    {
        const char *const one[] = { good[0], NULL };
        struct fake f = { one, 0, 0, 0, "", 0, "" };
        struct sim_command cmd;
        struct sim_driver_fault fault;

        exec_once(&f, &cmd, &fault);
        snprintf(ahead, sizeof ahead, "\"ahead_kmh\": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}");
        assert_non_null(strstr(f.asked, ahead));
    }
}

/* Nonsense is the controller's fault (exit 2), silence the program's (exit
 * 1); both say what happened. */
static void exec_refuses(void **state)
{
    static const char *const bad[] = {
        "hello", "{}", "{\"accel\": \"full\"}", "{\"accel\": 0.5", "{\"accel\": 0.5} x",
        "{\"accel\": 01}", "{\"accel\": .5}", "{\"accel\": NaN}", "{\"accel\": 1e999}",
        "{'accel': 1}", "{\"brake\": 0}", "[0.5, 0]", "", "{\"accel\": 0.5,}",
        "{\"accel\": 0.5, \"x\": \"\\q\"}", "{\"accel\\u0000x\": 0.5}",
    };

    (void)state;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        const char *const one[] = { bad[i], NULL };
        struct fake f = { one, 0, 0, 0, "", 0, "" };
        struct sim_command cmd;
        struct sim_driver_fault fault;

        if (exec_once(&f, &cmd, &fault) != SIM_EDRIVER)
            fail_msg("'%s' was taken as an answer", bad[i]);
        assert_int_equal(fault.kind, SIM_FAULT_CONTROLLER);
        assert_non_null(strstr(fault.text, "it answered '"));
    }
    {
        const char *const none[] = { NULL };
        struct fake f = { none, 0, 0, 0, "", 0, "" };
        struct sim_command cmd;
        struct sim_driver_fault fault;

        assert_int_equal(exec_once(&f, &cmd, &fault), SIM_EDRIVER);
        assert_int_equal(fault.kind, SIM_FAULT_SILENT);
        assert_non_null(strstr(fault.text, "./mine --gain 2: at t = 0.000 s: it exited"));
    }
}

/* As a shell splits a command, without expanding anything. */
static void split_as_a_shell(void **state)
{
    static const struct {
        const char *command;
        int n;
        const char *words[5];
    } cases[] = {
        { "python3 pi.py", 2, { "python3", "pi.py" } },
        { "  a   b\tc ", 3, { "a", "b", "c" } },
        { "'my file.py' \"x y\" z\\ w", 3, { "my file.py", "x y", "z w" } },
        { "a\"b\"'c'd", 1, { "abcd" } },
        { "\"\\\"q\\\" \\$HOME \\n\"", 1, { "\"q\" $HOME \\n" } },
        { "$HOME ~ *", 3, { "$HOME", "~", "*" } },
        { "''", 1, { "" } },
    };
    static const char *const refused[] = { "", "   ", "'open", "\"open", "ends\\" };
    char buf[256], *argv[8];
    const char *why;

    (void)state;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        int n = 0;

        if (program_split(cases[i].command, buf, sizeof buf, argv, 8, &why) != 0)
            fail_msg("'%s': %s", cases[i].command, why);
        while (argv[n] != NULL)
            n++;
        assert_int_equal(n, cases[i].n);
        for (int k = 0; k < n; k++)
            assert_string_equal(argv[k], cases[i].words[k]);
    }
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++)
        assert_int_equal(program_split(refused[i], buf, sizeof buf, argv, 8, &why), -1);
    assert_int_equal(program_split("a b c d e f g h i", buf, sizeof buf, argv, 8, &why), -1);
}

/* evsim-controller(7) documents every field a controller sees. */
static void fields_documented(void **state)
{
    const char *src = getenv("EVSIM_SRCDIR");
    char path[4096], *text;
    size_t len;
    FILE *f;

    (void)state;
    snprintf(path, sizeof path, "%s/man/evsim-controller.7", src != NULL ? src : ".");
    f = fopen(path, "r");
    if (f == NULL)
        fail_msg("cannot read %s", path);
    text = calloc(1, 1 << 16);
    assert_non_null(text);
    len = fread(text, 1, (1 << 16) - 1, f);
    fclose(f);
    assert_true(len > 0);
    for (int k = 0; k < DRIVER_VIEW_FIELDS; k++) {
        char entry[64];

        snprintf(entry, sizeof entry, "\n.B %s\n", driver_view_fields[k].name);
        if (strstr(text, entry) == NULL)
            fail_msg("evsim-controller(7) does not list the field %s", driver_view_fields[k].name);
    }
    assert_non_null(strstr(text, "ahead_kmh"));
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lua_sees_the_state),
        cmocka_unit_test(lua_rate_and_state),
        cmocka_unit_test(lua_answers),
        cmocka_unit_test(exec_protocol),
        cmocka_unit_test(exec_refuses),
        cmocka_unit_test(split_as_a_shell),
        cmocka_unit_test(fields_documented),
    };

    return RUN_TESTS(tests);
}
