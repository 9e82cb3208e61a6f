# Makefile.am - evsim: the simulation core (src/, a library with no I/O), the
# command line and dashboard front ends, decks, man pages and tests.

AM_CPPFLAGS = -I$(top_srcdir)/src -I$(top_builddir)/src -I$(top_builddir)
AM_CFLAGS = $(EVSIM_WARN_CFLAGS) $(EVSIM_SAN_CFLAGS)
AM_LDFLAGS = $(EVSIM_SAN_CFLAGS) $(EVSIM_CORE_CFLAGS)

# --- The simulation core: never curses, never terminal or file I/O. ---
noinst_LIBRARIES = src/libevsim.a
src_libevsim_a_CPPFLAGS = $(AM_CPPFLAGS) $(GSL_CFLAGS) $(INIH_CFLAGS) $(LUA_CFLAGS)
src_libevsim_a_CFLAGS = $(AM_CFLAGS) $(EVSIM_CORE_CFLAGS)
src_libevsim_a_SOURCES = \
	src/sim.h \
	src/roadload.c src/roadload.h src/catmull_rom.h \
	src/mass.c src/mass.h \
	src/transmission.c src/transmission.h \
	src/motor.c src/motor.h \
	src/controller.c src/controller.h \
	src/battery.c src/battery.h \
	src/hybrid.c src/hybrid.h \
	src/interp.c src/interp.h \
	src/solve.c src/solve.h \
	src/deck.c src/deck_keys.c src/deck_keys.h \
	src/config.c src/config.h \
	src/diag.c src/diag.h \
	src/fault.c src/fault.h \
	src/model.c src/model.h \
	src/schedule.c src/schedule.h \
	src/powertrain.c src/powertrain.h \
	src/engine.c \
	src/design.c \
	src/lqr.c src/lqr.h \
	src/regulator.c \
	src/stage.c \
	src/driver.c src/driver.h src/driver_view.c \
	src/driver_operator.c src/driver_micro.c src/driver_lqr.c src/driver_lua.c \
	src/driver_exec.c \
	src/quality.c \
	src/disturb.c \
	src/summary.c \
	src/card.c \
	src/builtin.c src/builtin.h
nodist_src_libevsim_a_SOURCES = src/builtin_data.c

# The decks and schedules the binary carries (tools/embed.sh).
EMBEDDED = \
	decks/testbed.deck decks/testbed-electric.deck decks/testbed-chopper.deck \
	decks/testbed-design.deck decks/shunt-chopper-cvt.deck decks/testbed.card \
	decks/udds.csv decks/hwfet.csv decks/us06.csv
BUILT_SOURCES = src/builtin_data.c
CLEANFILES = src/builtin_data.c
src/builtin_data.c: $(EMBEDDED) $(top_srcdir)/tools/embed.sh
	$(AM_V_GEN)$(MKDIR_P) src && \
	$(SHELL) $(top_srcdir)/tools/embed.sh $(top_srcdir) $(EMBEDDED) > $@-t && mv $@-t $@

CORE_LIBS = src/libevsim.a $(GSL_LIBS) $(INIH_LIBS) $(LUA_LIBS) $(LIBS)

# --- The application layer (app.h): decks and schedules from files, the
# command line's overrides, sessions, recordings and journals, the history,
# a batch run's output.  It prints and reads files; the core does not. ---
noinst_LIBRARIES += src/libevsimapp.a
src_libevsimapp_a_CPPFLAGS = $(AM_CPPFLAGS) $(SQLITE3_CFLAGS)
src_libevsimapp_a_SOURCES = \
	src/app.h \
	src/cli.c src/cli.h \
	src/options.c src/options.h \
	src/deckfile.c src/deckfile.h \
	src/setup.c src/setup.h \
	src/report.c src/report.h \
	src/fixed.c src/fixed.h \
	src/savefile.c src/savefile.h \
	src/session.c src/session.h \
	src/recording.c src/recording.h \
	src/recorder.c src/recorder.h \
	src/journal.c src/journal.h \
	src/datadir.c src/datadir.h \
	src/history.c src/history.h \
	src/pending.c src/pending.h \
	src/program.c src/program.h \
	src/batch.c src/batch.h \
	src/sweep.c src/sweep.h \
	src/heatmap.c src/heatmap.h
APP_LIBS = src/libevsimapp.a $(SQLITE3_LIBS) $(CORE_LIBS)

# --- The dashboard: curses lives here and only here; src/ never includes ui/. ---
noinst_LIBRARIES += ui/libevsimui.a
ui_libevsimui_a_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/ui $(NCURSESW_CFLAGS)
ui_libevsimui_a_SOURCES = \
	ui/canvas.c ui/canvas.h \
	ui/layout.c ui/layout.h \
	ui/dash.h ui/dashboard.c \
	ui/keys.c ui/keys.h \
	ui/terminal.c ui/terminal.h \
	ui/theme.c ui/theme.h \
	ui/widgets.c ui/widgets.h \
	ui/plot.c ui/plot.h \
	ui/view_trace.c ui/view_gauges.c ui/view_panels.c ui/view_overview.c \
	ui/dash_history.c ui/dash_replay.c \
	ui/cmd_drive.c ui/cmd_replay.c

# --- The command line: main and the batch commands. ---
bin_PROGRAMS = evsim
evsim_SOURCES = \
	src/main.c \
	src/cmd_check.c src/cmd_run.c src/cmd_design.c src/cmd_lqr.c src/cmd_compare.c \
	src/cmd_history.c src/cmd_sweep.c
evsim_LDADD = ui/libevsimui.a $(NCURSESW_LIBS) $(APP_LIBS)

# --- What is installed besides the binary. ---
dist_man_MANS = man/evsim.1 man/evsim-deck.5 man/evsim-recording.5 man/evsim-controller.7
decksdir = $(pkgdatadir)/decks
# Controllers of the user's own to start from (evsim-controller(7)).
EXAMPLES = decks/pi-speed.lua decks/eco-lookahead.lua decks/pi-speed.py
# gnuplot's heat map of a sweep's CSV (docs/sweep.md).
EXAMPLES += decks/sweep-map.gp
dist_decks_DATA = $(EMBEDDED) $(EXAMPLES)

# --- Tests: cmocka programs and shell scripts, all speaking TAP. ---
MODEL_TESTS = \
	tests/test_roadload tests/test_mass tests/test_transmission tests/test_motor \
	tests/test_controller tests/test_battery tests/test_hybrid tests/test_interp \
	tests/test_deck tests/test_schedule tests/test_engine tests/test_card \
	tests/test_lqr tests/test_quality tests/test_driver \
	tests/test_session tests/test_ui tests/test_savefile tests/test_history \
	tests/test_user_controller tests/test_property tests/test_fixed tests/test_solve
# tests/lqr_segment_ref: an independent simulation that controllers_cli.sh
# holds `evsim lqr --segment` against (a helper, not a test of its own).
check_PROGRAMS = $(MODEL_TESTS) tests/lqr_segment_ref
tests_lqr_segment_ref_SOURCES = tests/lqr_segment_ref.c
TEST_CPPFLAGS = $(AM_CPPFLAGS) $(CMOCKA_CFLAGS) $(GSL_CFLAGS)
TEST_LIBS = $(CORE_LIBS) $(CMOCKA_LIBS)
APP_TEST_LIBS = $(APP_LIBS) $(CMOCKA_LIBS)
tests_test_roadload_SOURCES = tests/test_roadload.c tests/ensure.h
tests_test_roadload_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_roadload_LDADD = $(TEST_LIBS)
tests_test_mass_SOURCES = tests/test_mass.c tests/ensure.h
tests_test_mass_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_mass_LDADD = $(TEST_LIBS)
tests_test_transmission_SOURCES = tests/test_transmission.c tests/ensure.h
tests_test_transmission_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_transmission_LDADD = $(TEST_LIBS)
tests_test_motor_SOURCES = tests/test_motor.c tests/ensure.h tests/fixtures.c tests/fixtures.h
tests_test_motor_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_motor_LDADD = $(TEST_LIBS)
tests_test_controller_SOURCES = tests/test_controller.c tests/ensure.h tests/fixtures.c tests/fixtures.h
tests_test_controller_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_controller_LDADD = $(TEST_LIBS)
tests_test_battery_SOURCES = tests/test_battery.c tests/ensure.h
tests_test_battery_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_battery_LDADD = $(TEST_LIBS)
tests_test_hybrid_SOURCES = tests/test_hybrid.c tests/ensure.h
tests_test_hybrid_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_hybrid_LDADD = $(TEST_LIBS)
tests_test_interp_SOURCES = tests/test_interp.c tests/ensure.h
tests_test_interp_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_interp_LDADD = $(TEST_LIBS)
tests_test_deck_SOURCES = tests/test_deck.c tests/ensure.h
tests_test_deck_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_deck_LDADD = $(TEST_LIBS)
tests_test_schedule_SOURCES = tests/test_schedule.c tests/ensure.h
tests_test_schedule_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_schedule_LDADD = $(TEST_LIBS)
tests_test_engine_SOURCES = tests/test_engine.c tests/ensure.h tests/fixtures.c tests/fixtures.h
tests_test_engine_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_engine_LDADD = $(TEST_LIBS)
tests_test_card_SOURCES = tests/test_card.c tests/ensure.h tests/fixtures.c tests/fixtures.h
tests_test_card_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_card_LDADD = $(TEST_LIBS)
tests_test_lqr_SOURCES = tests/test_lqr.c tests/ensure.h
tests_test_lqr_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_lqr_LDADD = $(TEST_LIBS)
tests_test_quality_SOURCES = tests/test_quality.c tests/ensure.h
tests_test_quality_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_quality_LDADD = $(TEST_LIBS)
tests_test_driver_SOURCES = tests/test_driver.c tests/ensure.h tests/fixtures.c tests/fixtures.h
tests_test_driver_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_driver_LDADD = $(TEST_LIBS)
tests_test_session_SOURCES = tests/test_session.c tests/ensure.h tests/fixtures.c tests/fixtures.h
tests_test_session_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_session_LDADD = $(APP_TEST_LIBS)
tests_test_fixed_SOURCES = tests/test_fixed.c tests/ensure.h
tests_test_fixed_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_fixed_LDADD = $(APP_TEST_LIBS)
tests_test_solve_SOURCES = tests/test_solve.c tests/ensure.h
tests_test_solve_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_solve_LDADD = $(TEST_LIBS)
tests_test_savefile_SOURCES = tests/test_savefile.c tests/ensure.h
tests_test_savefile_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_savefile_LDADD = $(APP_TEST_LIBS)
tests_test_history_SOURCES = tests/test_history.c tests/ensure.h
tests_test_history_CPPFLAGS = $(TEST_CPPFLAGS) $(SQLITE3_CFLAGS)
tests_test_history_LDADD = $(APP_TEST_LIBS)
tests_test_user_controller_SOURCES = tests/test_user_controller.c tests/ensure.h \
	tests/fixtures.c tests/fixtures.h
tests_test_user_controller_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_user_controller_LDADD = $(APP_TEST_LIBS)
tests_test_property_SOURCES = tests/test_property.c tests/ensure.h
tests_test_property_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_property_LDADD = $(TEST_LIBS)
tests_test_ui_SOURCES = tests/test_ui.c tests/ensure.h
tests_test_ui_CPPFLAGS = $(TEST_CPPFLAGS) -I$(top_srcdir)/ui $(NCURSESW_CFLAGS)
tests_test_ui_LDADD = ui/libevsimui.a $(NCURSESW_LIBS) $(APP_TEST_LIBS)

# The fuzz harnesses of the readers (tests/fuzz/fuzz.h): in every build,
# tests/fuzz_regress runs them over the inputs that once failed and their
# seeds; with ./configure CC=clang --enable-fuzzing they are libFuzzer
# targets too, and `make fuzz-smoke` runs each for FUZZ_SECONDS (30), failing
# on any finding (kept in tests/fuzz/findings/ to be made regress inputs).
FUZZ_HARNESSES = tests/fuzz/fuzz.h tests/fuzz/fuzz_common.c tests/fuzz/fuzz_deck.c \
	tests/fuzz/fuzz_card.c tests/fuzz/fuzz_schedule.c tests/fuzz/fuzz_recording.c
MODEL_TESTS += tests/fuzz_regress
tests_fuzz_regress_SOURCES = tests/fuzz_regress.c $(FUZZ_HARNESSES)
tests_fuzz_regress_CPPFLAGS = $(TEST_CPPFLAGS)
tests_fuzz_regress_LDADD = $(APP_LIBS)
FUZZ_SECONDS = 30
if FUZZING
FUZZ_TARGETS = tests/fuzz/fuzz_deck tests/fuzz/fuzz_card tests/fuzz/fuzz_schedule \
	tests/fuzz/fuzz_recording
noinst_PROGRAMS = $(FUZZ_TARGETS)
FUZZ_CPP_FLAGS = $(TEST_CPPFLAGS) -DEVSIM_LIBFUZZER
FUZZ_LINK_FLAGS = $(AM_LDFLAGS) -fsanitize=fuzzer
tests_fuzz_fuzz_deck_SOURCES = tests/fuzz/fuzz_deck.c tests/fuzz/fuzz_common.c tests/fuzz/fuzz.h
tests_fuzz_fuzz_deck_CPPFLAGS = $(FUZZ_CPP_FLAGS)
tests_fuzz_fuzz_deck_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_deck_LDADD = $(CORE_LIBS)
tests_fuzz_fuzz_card_SOURCES = tests/fuzz/fuzz_card.c tests/fuzz/fuzz_common.c tests/fuzz/fuzz.h
tests_fuzz_fuzz_card_CPPFLAGS = $(FUZZ_CPP_FLAGS)
tests_fuzz_fuzz_card_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_card_LDADD = $(CORE_LIBS)
tests_fuzz_fuzz_schedule_SOURCES = tests/fuzz/fuzz_schedule.c tests/fuzz/fuzz_common.c \
	tests/fuzz/fuzz.h
tests_fuzz_fuzz_schedule_CPPFLAGS = $(FUZZ_CPP_FLAGS)
tests_fuzz_fuzz_schedule_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_schedule_LDADD = $(CORE_LIBS)
tests_fuzz_fuzz_recording_SOURCES = tests/fuzz/fuzz_recording.c tests/fuzz/fuzz_common.c \
	tests/fuzz/fuzz.h
tests_fuzz_fuzz_recording_CPPFLAGS = $(FUZZ_CPP_FLAGS)
tests_fuzz_fuzz_recording_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_recording_LDADD = $(APP_LIBS)
# Each harness from its seeds (decks/, tests/fuzz/seeds/, its regress
# inputs) into a corpus of its own; a crash, leak, timeout or memory past
# the limit is a finding, and the target fails.
fuzz-smoke: $(FUZZ_TARGETS)
	@set -e; rm -rf tests/fuzz/corpus; $(MKDIR_P) tests/fuzz/findings; \
	for h in deck card schedule recording; do \
	  $(MKDIR_P) tests/fuzz/corpus/$$h; \
	  case $$h in \
	    deck) cp $(top_srcdir)/decks/*.deck tests/fuzz/corpus/$$h/ ;; \
	    card) cp $(top_srcdir)/decks/*.card tests/fuzz/corpus/$$h/ ;; \
	    schedule) cp $(top_srcdir)/decks/*.csv tests/fuzz/corpus/$$h/ ;; \
	  esac; \
	  for d in seeds regress; do \
	    if ls $(top_srcdir)/tests/fuzz/$$d/$$h/* >/dev/null 2>&1; then \
	      cp $(top_srcdir)/tests/fuzz/$$d/$$h/* tests/fuzz/corpus/$$h/; fi; \
	  done; \
	  echo "fuzz-smoke: $$h for $(FUZZ_SECONDS) s"; \
	  ./tests/fuzz/fuzz_$$h -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	    -max_len=65536 -print_final_stats=1 -close_fd_mask=2 \
	    -artifact_prefix=tests/fuzz/findings/$$h- \
	    tests/fuzz/corpus/$$h 2>tests/fuzz/fuzz-$$h.log \
	    || { tail -n 40 tests/fuzz/fuzz-$$h.log; echo "fuzz-smoke: $$h found something:" \
	         tests/fuzz/findings/$$h-*; exit 1; }; \
	  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' tests/fuzz/fuzz-$$h.log; \
	done
else
fuzz-smoke:
	@echo "fuzz-smoke: configure with CC=clang --enable-fuzzing first" >&2; exit 1
endif
.PHONY: fuzz-smoke
clean-local:
	rm -rf tests/fuzz/corpus tests/fuzz/findings tests/fuzz/fuzz-*.log

# The benchmark: `make bench` builds and runs it; its figures are printed, not asserted.
EXTRA_PROGRAMS = tests/bench
tests_bench_SOURCES = tests/bench.c
tests_bench_CPPFLAGS = $(TEST_CPPFLAGS)
tests_bench_LDADD = $(CORE_LIBS)
CLEANFILES += tests/bench
bench: tests/bench$(EXEEXT) evsim$(EXEEXT)
	EVSIM=./evsim$(EXEEXT) ./tests/bench$(EXEEXT)
.PHONY: bench

# The soak: `make soak` drives SOAK_HOURS (24) simulated hours with hand-overs
# and prints the resident memory each hour; it fails if the memory grows.
# tools/valgrind.sh runs batch commands and a scripted dashboard session
# under valgrind's memcheck.
EXTRA_PROGRAMS += tests/soak
tests_soak_SOURCES = tests/soak.c
tests_soak_CPPFLAGS = $(TEST_CPPFLAGS)
tests_soak_LDADD = $(APP_LIBS)
CLEANFILES += tests/soak
soak: tests/soak$(EXEEXT)
	./tests/soak$(EXEEXT)
.PHONY: soak

SCRIPT_TESTS = tests/bad_decks.sh tests/shipped_decks.sh tests/run_cli.sh tests/reference.sh \
	tests/controllers_cli.sh tests/dashboard.sh tests/dashboard_reading.sh \
	tests/dashboard_signals.sh tests/saved_drives.sh tests/user_controllers.sh \
	tests/history_faults.sh tests/hostile_inputs.sh tests/readme.sh tests/sweep.sh
TESTS = $(MODEL_TESTS) $(SCRIPT_TESTS)
TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
SH_LOG_COMPILER = $(SHELL)
# Sanitizer reports end the test that meets them; ncurses keeps its terminal
# tables to the end, which is no leak of ours (tests/lsan.supp).
AM_TESTS_ENVIRONMENT = \
	CMOCKA_MESSAGE_OUTPUT=TAP; export CMOCKA_MESSAGE_OUTPUT; \
	EVSIM=$(abs_top_builddir)/evsim; export EVSIM; \
	EVSIM_LQR_REF=$(abs_top_builddir)/tests/lqr_segment_ref; export EVSIM_LQR_REF; \
	EVSIM_SRCDIR=$(abs_top_srcdir); export EVSIM_SRCDIR; \
	ASAN_OPTIONS=abort_on_error=0:detect_leaks=1; export ASAN_OPTIONS; \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1; export UBSAN_OPTIONS; \
	LSAN_OPTIONS=suppressions=$(abs_top_srcdir)/tests/lsan.supp; export LSAN_OPTIONS; \
	XDG_DATA_HOME=$${TMPDIR:-/tmp}/evsim-check-data; export XDG_DATA_HOME;

EXTRA_DIST = \
	README.md NEWS.md .ci/run build-aux/tap-driver.sh \
	tools/embed.sh tools/refmap.py tools/make-bad-decks.py tools/reference-table.sh \
	tools/dashboard-budget.sh tools/valgrind.sh \
	docs \
	tests/tap.sh tests/tmux.sh tests/lsan.supp tests/bad-decks tests/lost_terminal.py \
	tests/fuzz/seeds tests/fuzz/regress \
	$(SCRIPT_TESTS)
