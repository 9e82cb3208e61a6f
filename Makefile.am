# Makefile.am - evsim in its layers, each a library that sees only the
# layers below it (its include path holds their folders and its own, so an
# include of a layer above does not compile):
#   src/core  the simulation: no I/O, no curses           sees nothing of ours
#   src/app   decks, runs, sessions, recordings, history  sees core
#   ui        the ncurses dashboard                        sees app, core
#   src/cmd   the commands and main                        sees them all
# then decks, man pages and tests.

CORE_INC = -I$(top_srcdir)/src/core -I$(top_builddir)/src/core
APP_INC = $(CORE_INC) -I$(top_srcdir)/src/app
UI_INC = $(APP_INC) -I$(top_srcdir)/ui
CMD_INC = $(UI_INC) -I$(top_srcdir)/src/cmd
AM_CPPFLAGS = -I$(top_builddir)
AM_CFLAGS = $(EVSIM_WARN_CFLAGS) $(EVSIM_SAN_CFLAGS)
AM_LDFLAGS = $(EVSIM_SAN_CFLAGS) $(EVSIM_CORE_CFLAGS)

# --- The simulation core: never curses, never terminal or file I/O. ---
noinst_LIBRARIES = src/core/libevsim.a
src_core_libevsim_a_CPPFLAGS = $(AM_CPPFLAGS) $(CORE_INC) $(GSL_CFLAGS) $(INIH_CFLAGS) $(LUA_CFLAGS)
src_core_libevsim_a_CFLAGS = $(AM_CFLAGS) $(EVSIM_CORE_CFLAGS)
src_core_libevsim_a_SOURCES = \
	src/core/sim.h \
	src/core/roadload.c src/core/roadload.h src/core/catmull_rom.h \
	src/core/mass.c src/core/mass.h \
	src/core/transmission.c src/core/transmission.h src/core/transmission_kinds.c \
	src/core/gearbox.c src/core/cvt.c src/core/reducer.c \
	src/core/motor.c src/core/motor.h src/core/motor_kinds.c src/core/motor_series.c src/core/motor_pm.c \
	src/core/motor_shunt.c \
	src/core/controller.c src/core/controller.h src/core/controller_dc.h \
	src/core/battery.c src/core/battery.h src/core/battery_kinds.c src/core/battery_lead_acid.c src/core/battery_li_ion.c \
	src/core/hybrid.c src/core/hybrid.h \
	src/core/interp.c src/core/interp.h \
	src/core/solve.c src/core/solve.h \
	src/core/deck.c src/core/deck_keys.c src/core/deck_keys.h \
	src/core/config.c src/core/config.h \
	src/core/diag.c src/core/diag.h \
	src/core/fault.c src/core/fault.h \
	src/core/model.c src/core/model.h \
	src/core/schedule.c src/core/schedule.h \
	src/core/powertrain.c src/core/powertrain.h src/core/drivetrain.h \
	src/core/engine.c \
	src/core/design.c \
	src/core/lqr.c src/core/lqr.h \
	src/core/regulator.c \
	src/core/stage.c src/core/stage.h src/core/stage_kinds.c src/core/stage_step.c \
	src/core/stage_chopper.c src/core/stage_continuous.c src/core/stage_inverter.c src/core/kind_table.h \
	src/core/driver.c src/core/driver.h src/core/driver_classes.c src/core/driver_view.c \
	src/core/driver_operator.c src/core/driver_micro.c src/core/driver_lqr.c src/core/driver_lua.c \
	src/core/driver_exec.c \
	src/core/quality.c \
	src/core/disturb.c \
	src/core/summary.c src/core/label.c src/core/hold.c \
	src/core/card.c \
	src/core/builtin.c src/core/builtin.h
nodist_src_core_libevsim_a_SOURCES = src/core/builtin_data.c

# The decks and schedules the binary carries (tools/embed.sh).
EMBEDDED = \
	decks/testbed.deck decks/testbed-electric.deck decks/testbed-chopper.deck \
	decks/testbed-design.deck decks/shunt-chopper-cvt.deck decks/testbed.card \
	decks/tesla-model3-rwd-2022.deck decks/nissan-leaf-40-2022.deck decks/vw-id4-pro-2022.deck \
	decks/udds.csv decks/hwfet.csv decks/us06.csv decks/wltc.csv decks/wltc-low.csv \
	decks/wltc-medium.csv decks/wltc-high.csv decks/wltc-extra-high.csv
BUILT_SOURCES = src/core/builtin_data.c
CLEANFILES = src/core/builtin_data.c
src/core/builtin_data.c: $(EMBEDDED) $(top_srcdir)/tools/embed.sh
	$(AM_V_GEN)$(MKDIR_P) src/core && \
	$(SHELL) $(top_srcdir)/tools/embed.sh $(top_srcdir) $(EMBEDDED) > $@-t && mv $@-t $@

CORE_LIBS = src/core/libevsim.a $(GSL_LIBS) $(INIH_LIBS) $(LUA_LIBS) $(LIBS)

# --- The application layer (src/app): decks and schedules from files, the
# command line's overrides, sessions, recordings and journals, the history,
# a batch run's output.  It reads and writes files; the core does not. ---
noinst_LIBRARIES += src/app/libevsimapp.a
src_app_libevsimapp_a_CPPFLAGS = $(AM_CPPFLAGS) $(APP_INC) $(SQLITE3_CFLAGS)
src_app_libevsimapp_a_SOURCES = \
	src/app/cli.c src/app/cli.h \
	src/app/fail.c src/app/fail.h \
	src/app/options.c src/app/options.h \
	src/app/deckfile.c src/app/deckfile.h \
	src/app/setup.c src/app/setup.h \
	src/app/json.c src/app/json.h \
	src/app/report.c src/app/report.h \
	src/app/fixed.c src/app/fixed.h \
	src/app/savefile.c src/app/savefile.h \
	src/app/session.c src/app/session.h \
	src/app/recording.c src/app/recording.h \
	src/app/recorder.c src/app/recorder.h \
	src/app/journal.c src/app/journal.h \
	src/app/datadir.c src/app/datadir.h \
	src/app/history.c src/app/history.h src/app/history_run.h \
	src/app/pending.c src/app/pending.h \
	src/app/program.c src/app/program.h \
	src/app/scenario.c src/app/scenario.h \
	src/app/batch.c src/app/batch.h \
	src/app/sweep.c src/app/sweep.h \
	src/app/sweep_join.c src/app/sweep_join.h \
	src/app/sweep_judge.c src/app/sweep_judge.h \
	src/app/colormap.c src/app/colormap.h \
	src/app/heatmap.c src/app/heatmap.h \
	src/app/svg.c src/app/svg.h \
	src/app/drive_figure.c src/app/drive_figure.h \
	src/app/sweep_figure.c src/app/sweep_figure.h
APP_LIBS = src/app/libevsimapp.a $(SQLITE3_LIBS) $(CORE_LIBS)

# --- The dashboard: curses lives here and only here; core and app never include ui/. ---
noinst_LIBRARIES += ui/libevsimui.a
ui_libevsimui_a_CPPFLAGS = $(AM_CPPFLAGS) $(UI_INC) $(NCURSESW_CFLAGS)
ui_libevsimui_a_SOURCES = \
	ui/canvas.c ui/canvas.h \
	ui/layout.c ui/layout.h \
	ui/keys.c ui/keys.h \
	ui/terminal.c ui/terminal.h \
	ui/theme.c ui/theme.h \
	ui/widgets.c ui/widgets.h \
	ui/plot.c ui/plot.h ui/plot_draw.c \
	ui/fit.c ui/fit.h \
	ui/rate.c ui/rate.h \
	ui/status.c ui/status.h \
	ui/dashboard.c ui/dashboard.h \
	ui/dash.h ui/dash_input.c \
	ui/dash_pace.c ui/dash_controls.c ui/dash_wheel.c \
	ui/dash_save.c ui/dash_journal.c ui/dash_restart.c ui/dash_seek.c ui/dash_recover.c \
	ui/dash_keep.c ui/dash_history.c ui/dash_play.c ui/dash_ghost.c ui/dash_whole.c \
	ui/dash_zoom.c \
	ui/frame.c ui/frame.h \
	ui/views.c ui/views.h \
	ui/view_trace.c ui/view_gauges.c ui/view_panels.c ui/view_overview.c ui/view_history.c \
	ui/view_fault.c ui/view_summary.c

# --- The command line: main and the batch commands. ---
bin_PROGRAMS = evsim
evsim_CPPFLAGS = $(AM_CPPFLAGS) $(CMD_INC)
evsim_SOURCES = \
	src/cmd/cmd.h src/cmd/main.c \
	src/cmd/say.c src/cmd/say.h src/cmd/parse.c src/cmd/parse.h \
	src/cmd/output.c src/cmd/output.h src/cmd/dash_options.c src/cmd/dash_options.h \
	src/cmd/cmd_check.c src/cmd/cmd_run.c src/cmd/cmd_design.c src/cmd/cmd_label.c \
	src/cmd/cmd_lqr.c src/cmd/cmd_compare.c src/cmd/cmd_history.c src/cmd/cmd_sweep.c \
	src/cmd/cmd_sweep_join.c \
	src/cmd/cmd_drive.c src/cmd/cmd_replay.c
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
	tests/test_user_controller tests/test_property tests/test_fixed tests/test_solve \
	tests/test_app_records tests/test_scenario tests/test_figure \
	tests/test_kinds
# tests/lqr_segment_ref: an independent simulation that controllers_cli.sh
# holds `evsim lqr --segment` against (a helper, not a test of its own).
check_PROGRAMS = $(MODEL_TESTS) tests/lqr_segment_ref tests/bench
tests_lqr_segment_ref_SOURCES = tests/lqr_segment_ref.c
TEST_CPPFLAGS = $(AM_CPPFLAGS) $(APP_INC) $(CMOCKA_CFLAGS) $(GSL_CFLAGS)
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
tests_test_kinds_SOURCES = tests/test_kinds.c tests/ensure.h tests/fixtures.c tests/fixtures.h
tests_test_kinds_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_kinds_LDADD = $(TEST_LIBS)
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
tests_test_deck_SOURCES = tests/test_deck.c tests/ensure.h tests/fixtures.c tests/fixtures.h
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
tests_test_app_records_SOURCES = tests/test_app_records.c tests/ensure.h
tests_test_app_records_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_app_records_LDADD = $(APP_TEST_LIBS)
tests_test_figure_SOURCES = tests/test_figure.c tests/ensure.h
tests_test_figure_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_figure_LDADD = $(APP_TEST_LIBS)
tests_test_scenario_SOURCES = tests/test_scenario.c tests/ensure.h tests/fixtures.c tests/fixtures.h
tests_test_scenario_CPPFLAGS = $(TEST_CPPFLAGS)
tests_test_scenario_LDADD = $(APP_TEST_LIBS)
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
tests_test_ui_SOURCES = tests/test_ui.c tests/ensure.h tests/fixtures.c tests/fixtures.h
tests_test_ui_CPPFLAGS = $(TEST_CPPFLAGS) $(UI_INC) $(NCURSESW_CFLAGS)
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

# The benchmark: `make bench` builds and runs it; its figures are printed, not asserted
# (tests/bench_json.sh holds its --json output to one JSON object, not its figures).
tests_bench_SOURCES = tests/bench.c
tests_bench_CPPFLAGS = $(TEST_CPPFLAGS)
tests_bench_LDADD = $(CORE_LIBS)
bench: tests/bench$(EXEEXT) evsim$(EXEEXT)
	EVSIM=./evsim$(EXEEXT) ./tests/bench$(EXEEXT)
.PHONY: bench

# The soak: `make soak` drives SOAK_HOURS (24) simulated hours with hand-overs
# and prints the resident memory each hour; it fails if the memory grows.
# tools/valgrind.sh runs batch commands and a scripted dashboard session
# under valgrind's memcheck.
EXTRA_PROGRAMS = tests/soak
tests_soak_SOURCES = tests/soak.c
tests_soak_CPPFLAGS = $(TEST_CPPFLAGS)
tests_soak_LDADD = $(APP_LIBS)
CLEANFILES += tests/soak
soak: tests/soak$(EXEEXT)
	./tests/soak$(EXEEXT)
.PHONY: soak

SCRIPT_TESTS = tests/bad_decks.sh tests/shipped_decks.sh tests/run_cli.sh tests/reference.sh \
	tests/controllers_cli.sh tests/dashboard.sh tests/dashboard_reading.sh \
	tests/dashboard_signals.sh tests/dashboard_watch.sh tests/dashboard_widths.sh tests/saved_drives.sh tests/user_controllers.sh \
	tests/history_faults.sh tests/hostile_inputs.sh tests/readme.sh tests/sweep.sh \
	tests/standalone.sh tests/layers.sh tests/sweep_shards.sh tests/bench_json.sh \
	tests/sweep_judge.sh tests/drive_figure.sh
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
	tools/dashboard-budget.sh tools/valgrind.sh tools/run-hashes.sh tools/layers.py \
	tools/epa-check.py tools/epa-2022-ev.csv \
	docs \
	tests/tap.sh tests/tmux.sh tests/lsan.supp tests/bad-decks tests/lost_terminal.py \
	tests/fuzz/seeds tests/fuzz/regress \
	$(SCRIPT_TESTS)
