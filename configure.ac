# configure.ac - evsim, the 1983 EVSIM electric-vehicle simulation with a live dashboard.
AC_PREREQ([2.69])
AC_INIT([evsim], [0.4.0], [], [evsim])
AC_CONFIG_SRCDIR([src/core/sim.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_HEADERS([build-config.h])
AM_INIT_AUTOMAKE([1.16 foreign subdir-objects -Wall -Werror color-tests])
AM_SILENT_RULES([yes])

# EVSIM_ENABLE_CHOICE(VAR, OPTION, CHOICES): --enable-OPTION=X for an X not in
# CHOICES stops configure, rather than being taken quietly as one of them.
m4_define([EVSIM_ENABLE_CHOICE],
  [evsim_choice=no
   for evsim_c in $3; do
     AS_IF([test "x$enable_$1" = "x$evsim_c"], [evsim_choice=yes])
   done
   AS_IF([test "x$evsim_choice" = xno],
     [AC_MSG_ERROR([--enable-$2=$enable_$1: expected one of: $3])])])

# A C11 compiler and a static-library archiver for the simulation core.
AC_PROG_CC
AS_CASE([$ac_cv_prog_cc_c11], [no], [AC_MSG_ERROR([evsim needs a C11 compiler])])
AM_PROG_AR
AC_PROG_RANLIB
AC_PROG_AWK
AC_PROG_SED

# The libraries of the field: ncursesw for the dashboard, GSL for the numerics,
# inih for decks, cmocka for the unit tests.
PKG_PROG_PKG_CONFIG
PKG_CHECK_MODULES([NCURSESW], [ncursesw])
PKG_CHECK_MODULES([GSL], [gsl])
PKG_CHECK_MODULES([INIH], [inih])
PKG_CHECK_MODULES([CMOCKA], [cmocka])
# Lua 5.4 for controllers of the user's own: a small, well-kept language made
# to be embedded and sandboxed, which control engineers already script in.
PKG_CHECK_MODULES([LUA], [lua5.4], [evsim_lua_pkg=lua5.4],
  [PKG_CHECK_MODULES([LUA], [lua-5.4], [evsim_lua_pkg=lua-5.4],
    [PKG_CHECK_MODULES([LUA], [lua54], [evsim_lua_pkg=lua54])])])
# SQLite for the history of drives: a well-kept store that takes two
# processes writing at once, which a file of our own would not.
PKG_CHECK_MODULES([SQLITE3], [sqlite3 >= 3.24])
AC_SEARCH_LIBS([sqrt], [m])
# Threads for `evsim sweep`, which runs its designs across the cores: in
# the C library of newer systems, in libpthread of older ones.
AC_SEARCH_LIBS([pthread_create], [pthread])

# Are the field's libraries linked in whole?  A run of evsim is a few
# milliseconds, and the dynamic loader's share of that (eight libraries, their
# relocations and symbol binding) is most of its start: linked statically,
# the C library alone is left to load.  The default takes their archives where
# they are installed and says when they are not; --disable-static-libs links
# them as shared libraries, as a distribution's package would.
AC_ARG_ENABLE([static-libs],
  [AS_HELP_STRING([--disable-static-libs],
    [link ncursesw, GSL, inih, Lua and SQLite as shared libraries])],
  [], [enable_static_libs=auto])
EVSIM_ENABLE_CHOICE([static_libs], [static-libs], [yes no auto])
AS_IF([test "x$enable_static_libs" != xno], [
  evsim_static_ok=yes
  # VAR_LIBS becomes the module's archives, then the C library's own parts
  # (libm, libdl, libpthread) and zlib as shared libraries.
  m4_foreach_w([evsim_mod], [NCURSESW:ncursesw GSL:gsl INIH:inih LUA:lua SQLITE3:sqlite3], [
    evsim_var=m4_substr(evsim_mod, 0, m4_index(evsim_mod, [:]))
    evsim_pkg=m4_substr(evsim_mod, m4_incr(m4_index(evsim_mod, [:])))
    AS_IF([test "x$evsim_pkg" = xlua], [evsim_pkg=$evsim_lua_pkg])
    evsim_own="" evsim_sys=""
    for evsim_l in `$PKG_CONFIG --static --libs $evsim_pkg`; do
      AS_CASE([$evsim_l],
        [-lm|-ldl|-lpthread|-lrt|-lc|-lz|-L*|-Wl,*], [evsim_sys="$evsim_sys $evsim_l"],
        [evsim_own="$evsim_own $evsim_l"])
    done
    eval "evsim_static_$evsim_var=\"-Wl,-Bstatic $evsim_own -Wl,-Bdynamic $evsim_sys\""
  ])
  evsim_save_LIBS=$LIBS
  LIBS="$evsim_static_NCURSESW $evsim_static_SQLITE3 $evsim_static_GSL $evsim_static_INIH $evsim_static_LUA $LIBS"
  AC_MSG_CHECKING([whether the libraries link statically])
  AC_LINK_IFELSE([AC_LANG_PROGRAM([[
      char gsl_sf_bessel_J0(void); char sqlite3_open_v2(void); char initscr(void);
      char ini_parse_string(void); char luaL_newstate(void);]],
    [[return gsl_sf_bessel_J0() + sqlite3_open_v2() + initscr() + ini_parse_string()
      + luaL_newstate();]])],
    [AC_MSG_RESULT([yes])], [AC_MSG_RESULT([no]); evsim_static_ok=no])
  LIBS=$evsim_save_LIBS
  AS_IF([test "x$evsim_static_ok" = xyes], [
    NCURSESW_LIBS=$evsim_static_NCURSESW
    GSL_LIBS=$evsim_static_GSL
    INIH_LIBS=$evsim_static_INIH
    LUA_LIBS=$evsim_static_LUA
    SQLITE3_LIBS=$evsim_static_SQLITE3
  ], [test "x$enable_static_libs" = xyes], [
    AC_MSG_ERROR([--enable-static-libs: the libraries' archives (.a) cannot be linked])
  ], [
    AC_MSG_WARN([linking the libraries as shared libraries: their archives are not all installed])
  ])
])

# Which warnings does this compiler take?  The code builds cleanly with all of them.
EVSIM_WARN_CFLAGS=""
m4_foreach_w([flag], [-Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes
    -Wmissing-prototypes -Wold-style-definition -Wpointer-arith -Wcast-qual
    -Wwrite-strings -Wundef -Wformat=2 -Wvla -Wdouble-promotion
    -Wnull-dereference -Wimplicit-fallthrough -Wmissing-include-dirs
    -Wfloat-conversion -Wsign-compare -Wredundant-decls], [
  AC_MSG_CHECKING([whether $CC accepts flag])
  evsim_save_CFLAGS=$CFLAGS
  CFLAGS="$CFLAGS -Werror flag"
  AC_COMPILE_IFELSE([AC_LANG_PROGRAM([], [])],
    [AC_MSG_RESULT([yes]); EVSIM_WARN_CFLAGS="$EVSIM_WARN_CFLAGS flag"],
    [AC_MSG_RESULT([no])])
  CFLAGS=$evsim_save_CFLAGS
])

# Is this --enable-werror?  CI builds with it so a new warning fails the build.
AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors])],
  [], [enable_werror=no])
EVSIM_ENABLE_CHOICE([werror], [werror], [yes no])
AS_IF([test "x$enable_werror" = xyes],
  [EVSIM_WARN_CFLAGS="$EVSIM_WARN_CFLAGS -Werror"])
AC_SUBST([EVSIM_WARN_CFLAGS])

# Is this --enable-sanitizers?  AddressSanitizer and UndefinedBehaviorSanitizer,
# stopping at the first report so that a test fails on it; a double converted
# to an integer it does not fit is undefined too, which GCC's "undefined"
# leaves out (float-cast-overflow).
AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with ASan and UBSan])],
  [], [enable_sanitizers=no])
EVSIM_ENABLE_CHOICE([sanitizers], [sanitizers], [yes no])
EVSIM_SAN_CFLAGS=""
AS_IF([test "x$enable_sanitizers" = xyes], [
  EVSIM_SAN_CFLAGS="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer -g"
  evsim_save_CFLAGS=$CFLAGS
  evsim_save_LDFLAGS=$LDFLAGS
  CFLAGS="$CFLAGS $EVSIM_SAN_CFLAGS"
  LDFLAGS="$LDFLAGS $EVSIM_SAN_CFLAGS"
  AC_MSG_CHECKING([whether $CC links with the sanitizers])
  AC_LINK_IFELSE([AC_LANG_PROGRAM([], [])], [AC_MSG_RESULT([yes])],
    [AC_MSG_RESULT([no]); AC_MSG_ERROR([--enable-sanitizers: $CC cannot link ASan/UBSan])])
  CFLAGS=$evsim_save_CFLAGS
  LDFLAGS=$evsim_save_LDFLAGS
])
AM_CONDITIONAL([SANITIZERS], [test "x$enable_sanitizers" = xyes])

# Is this --enable-fuzzing?  libFuzzer targets of the readers (tests/fuzz/),
# everything built with its coverage and the sanitizers: clang only.
AC_ARG_ENABLE([fuzzing],
  [AS_HELP_STRING([--enable-fuzzing], [build the libFuzzer harnesses (CC=clang); make fuzz-smoke runs them])],
  [], [enable_fuzzing=no])
EVSIM_ENABLE_CHOICE([fuzzing], [fuzzing], [yes no])
AS_IF([test "x$enable_fuzzing" = xyes], [
  EVSIM_SAN_CFLAGS="-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer -g"
  evsim_save_CFLAGS=$CFLAGS
  evsim_save_LDFLAGS=$LDFLAGS
  CFLAGS="$CFLAGS -fsanitize=fuzzer"
  LDFLAGS="$LDFLAGS -fsanitize=fuzzer"
  AC_MSG_CHECKING([whether $CC builds libFuzzer targets])
  AC_LINK_IFELSE([AC_LANG_SOURCE([[
#include <stddef.h>
#include <stdint.h>
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }
]])], [AC_MSG_RESULT([yes])],
    [AC_MSG_RESULT([no]); AC_MSG_ERROR([--enable-fuzzing: $CC has no libFuzzer; configure CC=clang --enable-fuzzing])])
  CFLAGS=$evsim_save_CFLAGS
  LDFLAGS=$evsim_save_LDFLAGS
])
AM_CONDITIONAL([FUZZING], [test "x$enable_fuzzing" = xyes])
AC_SUBST([EVSIM_SAN_CFLAGS])

# The simulation core with link-time optimisation: an increment is a chain
# of small model functions, a file to each equation group as the report
# groups them, and inlining them across files makes a FUDS about a tenth
# faster (make bench).  Floating point is unchanged (no contraction, no
# fast-math): the figures are the same to the last bit.  Off with
# --disable-lto, and under the sanitizers or the fuzzing build, which want
# the code as written.
AC_ARG_ENABLE([lto],
  [AS_HELP_STRING([--disable-lto], [build the simulation core without link-time optimisation])],
  [], [enable_lto=yes])
EVSIM_ENABLE_CHOICE([lto], [lto], [yes no])
EVSIM_CORE_CFLAGS=""
AS_IF([test "x$enable_lto" = xyes && test "x$enable_sanitizers" != xyes && test "x$enable_fuzzing" != xyes], [
  # The core is an archive: $AR and $RANLIB must index the LTO objects
  # (the compiler's plugin), so the test links a program against one.
  AC_MSG_CHECKING([whether $CC, $AR and $RANLIB optimise an archive across files (-flto=auto)])
  evsim_save_CFLAGS=$CFLAGS
  evsim_save_LDFLAGS=$LDFLAGS
  evsim_save_LIBS=$LIBS
  CFLAGS="$CFLAGS -flto=auto"
  LDFLAGS="$LDFLAGS -flto=auto"
  evsim_lto=no
  rm -f libconftest.a
  AC_COMPILE_IFELSE([AC_LANG_SOURCE([[int evsim_lto_probe(void);
int evsim_lto_probe(void) { return 0; }]])],
    [AS_IF([$AR cr libconftest.a conftest.$ac_objext >&AS_MESSAGE_LOG_FD 2>&1 &&
            $RANLIB libconftest.a >&AS_MESSAGE_LOG_FD 2>&1], [
       LIBS="./libconftest.a $LIBS"
       AC_LINK_IFELSE([AC_LANG_PROGRAM([[int evsim_lto_probe(void);]],
                                       [[return evsim_lto_probe();]])],
         [evsim_lto=yes])])])
  rm -f libconftest.a
  AC_MSG_RESULT([$evsim_lto])
  AS_IF([test "x$evsim_lto" = xyes], [EVSIM_CORE_CFLAGS="-flto=auto"])
  CFLAGS=$evsim_save_CFLAGS
  LDFLAGS=$evsim_save_LDFLAGS
  LIBS=$evsim_save_LIBS
])
AC_SUBST([EVSIM_CORE_CFLAGS])

# Is tmux here?  The dashboard tests drive the real binary in it, as a user would.
AC_PATH_PROG([TMUX], [tmux], [])
AC_SUBST([TMUX])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
