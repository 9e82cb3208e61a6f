/*
 * driver_lua.c - a controller of the user's own in Lua 5.4 (evsim-controller(7)):
 * the script defines control(s), called at its sample rate, which returns
 * accel, brake (each 0-1); the power stage meets the accelerator as the
 * operator's pedal is met.  It runs in a sandbox: the base functions, math,
 * string, table and utf8, no files, programs or debug library, text chunks
 * only, a memory cap and an instruction budget for every call.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include "driver.h"
#include "fault.h"

#define LUA_MEMORY_CAP (64u << 20)   /* bytes a script may hold */
#define LUA_HOOK_EVERY 1000          /* VM instructions between counts */
#define LUA_CALL_BUDGET 10000        /* counts a call of control may take: 10^7 instructions */
#define LUA_LOAD_BUDGET 100000       /* and the script's body or init: 10^8 */
#define LUA_SAMPLE_HZ_MIN 0.1
#define LUA_SAMPLE_HZ_MAX 100.0

struct lua_driver {
    lua_State *L;
    struct sim_driver *d;
    size_t used, cap;                /* bytes held, and the most allowed */
    long budget;                     /* counts left in the call under way */
    long budget_given;               /* and how many it had */
    bool refused;                    /* the cap refused memory in the call under way */
    const char *calling;             /* what runs: "control", "init", "the script" */
    const struct sim *sim;           /* the sim, while control runs (schedule_at) */
    struct driver_vehicle vehicle;   /* for init(deck) */
    const void *control;             /* the control function, while it runs */
    int return_line;                 /* the line its last return was at, for a bad answer */
};

/* Every allocation of the script's state, held to the cap: Lua turns a
 * refusal into a "not enough memory" error the script cannot outgrow. */
static void *lua_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
    struct lua_driver *ld = ud;
    size_t old = ptr != NULL ? osize : 0;
    void *p;

    if (nsize == 0) {
        free(ptr);
        ld->used -= old;
        return NULL;
    }
    if (nsize > old && ld->used + (nsize - old) > ld->cap) {
        ld->refused = true;
        return NULL;
    }
    p = realloc(ptr, nsize);
    if (p != NULL)
        ld->used = ld->used - old + nsize;
    return p;
}

static struct lua_driver *self_of(lua_State *L)
{
    return *(struct lua_driver **)lua_getextraspace(L);
}

static void hook(lua_State *L, lua_Debug *ar);

/* Every LUA_HOOK_EVERY instructions: a call that has used its budget stops
 * where it is.  From then on the hook runs at every instruction, so a
 * script that catches the error with pcall meets it again at its next
 * instruction, outside the pcall, until it is out. */
static void count_hook(lua_State *L, lua_Debug *ar)
{
    struct lua_driver *ld = self_of(L);

    if (--ld->budget > 0)
        return;
    if (ld->budget == 0)
        lua_sethook(L, hook, LUA_MASKCOUNT, 1);
    lua_getinfo(L, "Sl", ar);
    lua_pushfstring(L, "%s:%d: %s ran past %d million instructions (a loop that never ends?)",
                    ar->short_src, ar->currentline, ld->calling,
                    (int)(ld->budget_given * LUA_HOOK_EVERY / 1000000));
    lua_error(L);
}

/* A function returns: if it is control, the line of its return, so that a
 * bad answer is reported where it was given, not where control begins. */
static void return_hook(lua_State *L, lua_Debug *ar)
{
    struct lua_driver *ld = self_of(L);

    if (ld->control == NULL || !lua_getinfo(L, "fl", ar))
        return;
    if (lua_topointer(L, -1) == ld->control && ar->currentline > 0)
        ld->return_line = ar->currentline;
    lua_pop(L, 1);
}

/* The one hook Lua allows: the budget's count, and control's returns. */
static void hook(lua_State *L, lua_Debug *ar)
{
    if (ar->event == LUA_HOOKRET)
        return_hook(L, ar);
    else
        count_hook(L, ar);
}

/* print: each line to the front end (the status line, or stderr), never to
 * the terminal behind its back. */
static int sandbox_print(lua_State *L)
{
    const struct sim_driver_host *host = self_of(L)->d->spec.host;
    int n = lua_gettop(L);
    luaL_Buffer b;

    luaL_buffinit(L, &b);
    for (int i = 1; i <= n; i++) {
        if (i > 1)
            luaL_addchar(&b, '\t');
        luaL_tolstring(L, i, NULL);
        luaL_addvalue(&b);
    }
    luaL_pushresult(&b);
    if (host != NULL && host->say != NULL)
        host->say(host->ctx, lua_tostring(L, -1));
    return 0;
}

/* load, for text chunks only: a binary chunk could do what no script can. */
static int sandbox_load(lua_State *L)
{
    int n = lua_gettop(L);

    lua_pushvalue(L, lua_upvalueindex(1));
    lua_pushvalue(L, 1);
    if (n >= 2)
        lua_pushvalue(L, 2);
    else
        lua_pushnil(L);
    lua_pushliteral(L, "t");
    if (n >= 4)
        lua_pushvalue(L, 4);
    lua_call(L, n >= 4 ? 4 : 3, LUA_MULTRET);
    return lua_gettop(L) - n;
}

/* setmetatable, refusing a finalizer: Lua runs __gc with its hooks off, so
 * a finalizer could loop beyond the instruction budget's reach. */
static int sandbox_setmetatable(lua_State *L)
{
    if (lua_istable(L, 2)) {
        lua_pushliteral(L, "__gc");
        if (lua_rawget(L, 2) != LUA_TNIL)
            return luaL_error(L, "setmetatable: a controller may not have __gc finalizers");
    }
    lua_settop(L, 2);
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, 2, 1);
    return 1;
}

/* math.randomseed(): without a seed, the same one every run. */
static int sandbox_randomseed(lua_State *L)
{
    int n = lua_gettop(L);

    lua_pushvalue(L, lua_upvalueindex(1));
    if (n == 0)
        lua_pushinteger(L, 1983);
    else
        lua_insert(L, 1);
    lua_call(L, n == 0 ? 1 : n, LUA_MULTRET);
    return lua_gettop(L);
}

/* string.find, plain only: Lua's pattern matcher runs in C, where the
 * instruction budget cannot stop a pattern that backtracks for hours. */
static int sandbox_find(lua_State *L)
{
    lua_settop(L, 3);
    lua_pushboolean(L, 1);
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, 4, LUA_MULTRET);
    return lua_gettop(L);
}

/* Replace a library function with a wrapper that has the original as its
 * upvalue. */
static void wrap(lua_State *L, const char *lib, const char *name, lua_CFunction fn)
{
    if (lib != NULL)
        lua_getglobal(L, lib);
    else
        lua_pushglobaltable(L);
    lua_getfield(L, -1, name);
    lua_pushcclosure(L, fn, 1);
    lua_setfield(L, -2, name);
    lua_pop(L, 1);
}

/* s.schedule_at(t) (or s:schedule_at(t)): the schedule's speed at time t. */
static int schedule_at(lua_State *L)
{
    struct lua_driver *ld = self_of(L);
    int arg = lua_istable(L, 1) ? 2 : 1;
    double t = luaL_checknumber(L, arg);

    lua_pushnumber(L, ld->sim != NULL ? sim_schedule_at(ld->sim, t) : 0.0);
    return 1;
}

/* The libraries a controller needs, and nothing that reaches outside (a
 * lua_CFunction, run protected). */
static int open_sandbox(lua_State *L)
{
    static const luaL_Reg libs[] = {
        { LUA_GNAME, luaopen_base },         { LUA_MATHLIBNAME, luaopen_math },
        { LUA_STRLIBNAME, luaopen_string },  { LUA_TABLIBNAME, luaopen_table },
        { LUA_UTF8LIBNAME, luaopen_utf8 },
    };
    static const char *const gone[] = { "dofile", "loadfile", "require" };
    static const char *const patterns[] = { "match", "gmatch", "gsub" };

    for (size_t i = 0; i < sizeof libs / sizeof libs[0]; i++) {
        luaL_requiref(L, libs[i].name, libs[i].func, 1);
        lua_pop(L, 1);
    }
    for (size_t i = 0; i < sizeof gone / sizeof gone[0]; i++) {
        lua_pushnil(L);
        lua_setglobal(L, gone[i]);
    }
    lua_getglobal(L, "string");
    for (size_t i = 0; i < sizeof patterns / sizeof patterns[0]; i++) {
        lua_pushnil(L);
        lua_setfield(L, -2, patterns[i]);
    }
    lua_pop(L, 1);
    wrap(L, NULL, "load", sandbox_load);
    wrap(L, NULL, "setmetatable", sandbox_setmetatable);
    wrap(L, "math", "randomseed", sandbox_randomseed);
    wrap(L, "string", "find", sandbox_find);
    lua_pushcfunction(L, sandbox_print);
    lua_setglobal(L, "print");
    /* The same random numbers every run, so that a run repeats. */
    lua_getglobal(L, "math");
    lua_getfield(L, -1, "randomseed");
    lua_call(L, 0, 0);
    lua_pop(L, 1);
    /* schedule_at, one closure for every sample's table. */
    lua_pushcfunction(L, schedule_at);
    lua_setfield(L, LUA_REGISTRYINDEX, "evsim.schedule_at");
    return 0;
}

/* What a failed protected call left (status): its message, which Lua gives
 * as "FILE:LINE: ..." for errors in the script's code. */
static enum sim_status failed(struct lua_driver *ld, int status)
{
    const char *msg = lua_tostring(ld->L, -1);
    enum sim_status st;

    if (status == LUA_ERRMEM || ld->refused)
        st = driver_fail(ld->d, SIM_FAULT_CONTROLLER,
                         "%s: %s ran out of the %u MB a script may hold (not enough memory)",
                         ld->d->spec.source, ld->calling, LUA_MEMORY_CAP >> 20);
    else if (msg != NULL)
        st = driver_fail(ld->d, SIM_FAULT_CONTROLLER, "%s", msg);
    else
        st = driver_fail(ld->d, SIM_FAULT_CONTROLLER, "%s: %s raised an error object (a %s value)",
                         ld->d->spec.source, ld->calling, luaL_typename(ld->L, -1));
    lua_settop(ld->L, 0);
    return st;
}

/* What a protected step works on: every call into the script's state
 * happens inside one, so that no Lua error (a metamethod, memory) meets C
 * code unprotected. */
struct step {
    struct lua_driver *ld;
    const struct sim *s;
    const struct sim_state *st;
    double accel, brake;
};

/* Run fn(L) protected, with the budget for `what`. */
static enum sim_status run_protected(struct lua_driver *ld, lua_CFunction fn, struct step *p,
                                     const char *what, long budget)
{
    int status;

    ld->calling = what;
    ld->budget = ld->budget_given = budget;
    ld->refused = false;
    ld->sim = p->s;
    ld->control = NULL;
    lua_sethook(ld->L, hook, LUA_MASKCOUNT | LUA_MASKRET, LUA_HOOK_EVERY);
    lua_settop(ld->L, 0);
    lua_pushcfunction(ld->L, fn);
    lua_pushlightuserdata(ld->L, p);
    status = lua_pcall(ld->L, 1, 0, 0);
    ld->sim = NULL;
    if (status != LUA_OK)
        return failed(ld, status);
    lua_settop(ld->L, 0);
    return SIM_OK;
}

/* Raise "FILE: message" from C, as the script's own errors read. */
static int script_error(lua_State *L, const struct lua_driver *ld, const char *what)
{
    lua_pushfstring(L, "%s: %s", ld->d->spec.source, what);
    return lua_error(L);
}

/* The vehicle, for init(deck): driver_vehicle's fields, and dt. */
static void push_deck(lua_State *L, const struct lua_driver *ld)
{
    const struct driver_vehicle *v = &ld->vehicle;
    const struct {
        const char *name;
        double value;
    } number[] = {
        { "test_mass_kg", v->test_mass_kg },   { "rated_kw", v->rated_kw },
        { "max_kw", v->max_kw },               { "max_armature_a", v->max_armature_a },
        { "max_speed_kmh", v->max_speed_kmh }, { "top_speed_kmh", v->top_speed_kmh },
        { "nominal_v", v->nominal_v },         { "motor_v_max", v->motor_v_max },
        { "schedule_s", v->schedule_s },       { "dt", ld->d->interval_s },
    };

    lua_createtable(L, 0, 14);
    for (size_t i = 0; i < sizeof number / sizeof number[0]; i++) {
        lua_pushnumber(L, number[i].value);
        lua_setfield(L, -2, number[i].name);
    }
    lua_pushinteger(L, v->steps);
    lua_setfield(L, -2, "steps");
    lua_createtable(L, v->steps, 0);
    for (int i = 0; i < v->steps; i++) {
        lua_pushnumber(L, v->step_fractions[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "step_fractions");
    lua_pushstring(L, v->schedule);
    lua_setfield(L, -2, "schedule");
}

/* The script starts: the sandbox, its body, its control and sample_hz
 * checked, init(deck) if it has one. */
static int start(lua_State *L)
{
    struct step *p = lua_touserdata(L, 1);
    struct lua_driver *ld = p->ld;
    const struct sim_driver_spec *spec = &ld->d->spec;
    char chunk[SIM_PATH_MAX + 2];
    int type;

    lua_pushcfunction(L, open_sandbox);
    lua_call(L, 0, 0);
    /* Messages name the file as given: "@FILE" makes Lua say "FILE:LINE:". */
    snprintf(chunk, sizeof chunk, "@%s", spec->source);
    ld->calling = "the script";
    if (luaL_loadbufferx(L, spec->text, spec->len, chunk, "t") != LUA_OK) {
        const char *msg = lua_tostring(L, -1);

        if (msg != NULL && strncmp(msg, "attempt to load a binary chunk", 30) == 0)
            return script_error(L, ld, "a precompiled (binary) chunk; evsim runs Lua source "
                                       "text only");
        return lua_error(L);
    }
    lua_call(L, 0, 0);
    if (lua_getglobal(L, "control") != LUA_TFUNCTION)
        return script_error(L, ld, "defines no function control(s)");
    lua_pop(L, 1);
    type = lua_getglobal(L, "sample_hz");
    if (type != LUA_TNIL) {
        double hz = lua_tonumber(L, -1);

        if (type != LUA_TNUMBER || !(hz >= LUA_SAMPLE_HZ_MIN && hz <= LUA_SAMPLE_HZ_MAX)) {
            lua_pushfstring(L, "%s: sample_hz must be a number from %f to %f (samples a second)",
                            spec->source, LUA_SAMPLE_HZ_MIN, LUA_SAMPLE_HZ_MAX);
            return lua_error(L);
        }
        ld->d->interval_s = 1.0 / hz;
    }
    lua_pop(L, 1);
    if (lua_getglobal(L, "init") == LUA_TFUNCTION) {
        ld->calling = "init";
        push_deck(L, ld);
        lua_call(L, 1, 0);
    }
    return 0;
}

static void lua_driver_free(void *self)
{
    struct lua_driver *ld = self;

    if (ld == NULL)
        return;
    if (ld->L != NULL)
        lua_close(ld->L);
    free(ld);
}

/* Nothing should reach Lua's panic, every call being protected; if it
 * does, it is evsim's mistake, not the script's. */
static int panic(lua_State *L)
{
    const char *msg = lua_tostring(L, -1);

    fault_assert(msg != NULL ? msg : "a Lua error outside any protected call", __FILE__,
                 __LINE__);
}

static enum sim_status lua_create(struct sim_driver *d, struct sim *s)
{
    struct lua_driver *ld;
    struct step p;
    enum sim_status st;

    if (d->spec.text == NULL)
        return SIM_EDECK;   /* the front end read no script */
    ld = calloc(1, sizeof *ld);
    if (ld == NULL)
        return SIM_ENOMEM;
    d->self = ld;
    ld->d = d;
    ld->cap = LUA_MEMORY_CAP;
    ld->L = lua_newstate(lua_alloc, ld);
    if (ld->L == NULL)
        return SIM_ENOMEM;
    *(struct lua_driver **)lua_getextraspace(ld->L) = ld;
    lua_atpanic(ld->L, panic);
    st = driver_vehicle_of(s, &ld->vehicle);
    if (st != SIM_OK)
        return st;
    p = (struct step){ .ld = ld, .s = s };
    return run_protected(ld, start, &p, "the script", LUA_LOAD_BUDGET);
}

/* The sample's table: every field of the view, and schedule_at. */
static void push_state(lua_State *L, const struct sim_driver *d, const struct sim *s,
                       const struct sim_state *st)
{
    double v[DRIVER_VIEW_FIELDS];

    driver_view(d, s, st, v);
    lua_createtable(L, 0, DRIVER_VIEW_FIELDS + 1);
    for (int i = 0; i < DRIVER_VIEW_FIELDS; i++) {
        if (driver_view_fields[i].kind == VIEW_BOOL)
            lua_pushboolean(L, v[i] != 0.0);
        else
            lua_pushnumber(L, v[i]);
        lua_setfield(L, -2, driver_view_fields[i].name);
    }
    lua_getfield(L, LUA_REGISTRYINDEX, "evsim.schedule_at");
    lua_setfield(L, -2, "schedule_at");
}

/* One of control's answers: a number (brake may be left out), finite. */
static bool answer(lua_State *L, int idx, bool optional, double *out)
{
    if (optional && lua_isnoneornil(L, idx)) {
        *out = 0.0;
        return true;
    }
    *out = lua_tonumber(L, idx);
    return lua_type(L, idx) == LUA_TNUMBER && isfinite(*out);
}

/* A sample: control(s), its two answers checked. */
static int sample(lua_State *L)
{
    struct step *p = lua_touserdata(L, 1);
    lua_Debug ar;
    char got[2][48];

    if (lua_getglobal(L, "control") != LUA_TFUNCTION)
        return script_error(L, p->ld, "control(s) is no longer a function");
    lua_pushvalue(L, -1);
    lua_getinfo(L, ">S", &ar);   /* where control is defined, if no return is seen */
    p->ld->control = lua_topointer(L, -1);
    p->ld->return_line = ar.linedefined;
    push_state(L, p->ld->d, p->s, p->st);
    lua_call(L, 1, 2);
    p->ld->control = NULL;
    if (answer(L, -2, false, &p->accel) && answer(L, -1, true, &p->brake))
        return 0;
    for (int i = 0; i < 2; i++) {
        if (lua_type(L, i - 2) == LUA_TNUMBER)
            snprintf(got[i], sizeof got[i], "%g", lua_tonumber(L, i - 2));
        else
            snprintf(got[i], sizeof got[i], "%s", luaL_typename(L, i - 2));
    }
    lua_pushfstring(L, "%s:%d: control returned %s, %s where it should return accel, brake "
                       "(numbers from 0 to 1)",
                    ar.short_src, p->ld->return_line, got[0], got[1]);
    return lua_error(L);
}

static enum sim_status lua_sample(struct sim_driver *d, const struct sim *s,
                                  const struct sim_state *st, struct driver_ask *ask)
{
    struct step p = { d->self, s, st, 0.0, 0.0 };
    enum sim_status status = run_protected(d->self, sample, &p, "control", LUA_CALL_BUDGET);

    if (status != SIM_OK) {
        size_t used = strlen(d->fault.text);

        snprintf(d->fault.text + used, sizeof d->fault.text - used, " (at t = %.3f s)", st->t_s);
        return status;
    }
    driver_ask_pedal(st, p.accel, p.brake, ask);
    return SIM_OK;
}

/* "lua pi.lua": the file's name, without its directories. */
static void lua_describe(const struct sim_driver_spec *spec, char *out, size_t n)
{
    const char *src = spec->source != NULL ? spec->source : "?";
    const char *slash = strrchr(src, '/');

    snprintf(out, n, "lua %s", slash != NULL ? slash + 1 : src);
}

static const struct sim_driver_ops lua_ops = {
    .states = driver_states_asked,
    .create = lua_create,
    .sample = lua_sample,
    .describe = lua_describe,
    .free = lua_driver_free,
};

const struct sim_driver_class driver_lua_class = {
    .name = "lua",
    .title = "your Lua controller",
    .arg = "FILE",
    .wants_text = true,
    .key = 'u',
    .key_label = "yours",
    .compare = SIM_COMPARE_STAGES | SIM_COMPARE_REGULATORS,
    .ops = &lua_ops,
};
