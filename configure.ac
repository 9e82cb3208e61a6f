# configure.ac - evsim, the 1983 EVSIM electric-vehicle simulation with a live dashboard.
AC_PREREQ([2.69])
AC_INIT([evsim], [0.3.0], [], [evsim])
AC_CONFIG_SRCDIR([src/sim.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_HEADERS([build-config.h])
AM_INIT_AUTOMAKE([1.16 foreign subdir-objects -Wall -Werror color-tests])
AM_SILENT_RULES([yes])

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
PKG_CHECK_MODULES([LUA], [lua5.4], [],
  [PKG_CHECK_MODULES([LUA], [lua-5.4], [], [PKG_CHECK_MODULES([LUA], [lua54])])])
# SQLite for the history of drives: a well-kept store that takes two
# processes writing at once, which a file of our own would not.
PKG_CHECK_MODULES([SQLITE3], [sqlite3 >= 3.24])
AC_SEARCH_LIBS([sqrt], [m])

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

# Is tmux here?  The dashboard tests drive the real binary in it, as a user would.
AC_PATH_PROG([TMUX], [tmux], [])
AC_SUBST([TMUX])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
