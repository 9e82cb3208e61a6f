/* test_savefile.c - a save interrupted at every stage leaves the old file or
 * the new one, whole: a child process saves and is killed (SIGKILL, as a
 * crash or a power cut would stop it) midway through its writing and at each
 * stage of the commit; the parent reads what is left.  And recordings that
 * are cut short or corrupt are refused with the line that is wrong. */
#include "ensure.h"
#include "fail.h"
#include "journal.h"
#include "recording.h"
#include "savefile.h"
#include "session.h"
#include "sim.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>


/* The readers, their problem as the text a front end shows ("FILE:LINE: what"). */
static int parse_text(const char *text, size_t len, const char *file, struct recording *r,
                      char *err, size_t n)
{
    struct fail why;
    int rc;

    fail_clear(&why);
    rc = recording_parse(text, len, file, r, &why);
    err[0] = '\0';
    if (why.n > 0)
        fail_line_text(&why, 0, NULL, err, n);
    return rc;
}

static int parse_journal_text(const char *text, size_t len, const char *file, struct recording *r,
                              long *at, char *err, size_t n)
{
    struct fail why;
    int rc;

    fail_clear(&why);
    rc = recording_parse_journal(text, len, file, r, at, &why);
    err[0] = '\0';
    if (why.n > 0)
        fail_line_text(&why, 0, NULL, err, n);
    return rc;
}

static int kill_at;

static void killer(int stage)
{
    if (stage == kill_at)
        raise(SIGKILL);
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf = calloc(1, 1 << 16);

    assert_non_null(f);
    assert_non_null(buf);
    fread(buf, 1, (1 << 16) - 1, f);
    fclose(f);
    return buf;
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");

    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

/* The entries of a directory but . and .. */
static int entries(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;

    assert_non_null(d);
    while ((e = readdir(d)) != NULL)
        n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    closedir(d);
    return n;
}

/* The child's save of text, killed at stage (0: halfway through writing). */
static void save_killed(const char *path, const char *text, int stage)
{
    pid_t pid = fork();
    int status;

    assert_true(pid >= 0);
    if (pid == 0) {
        struct savefile sf;
        const char *why;
        size_t n = strlen(text);

        kill_at = stage;
        savefile_set_stage_hook(killer);
        if (savefile_open(&sf, path, &why) != 0)
            _exit(3);
        fwrite(text, 1, n / 2, sf.f);
        if (stage == 0) {
            fflush(sf.f);
            raise(SIGKILL);
        }
        fwrite(text + n / 2, 1, n - n / 2, sf.f);
        if (savefile_commit(&sf, &why) != 0)
            _exit(4);
        _exit(0);
    }
    assert_int_equal(waitpid(pid, &status, 0), pid);
    /* Killed where asked; or, past the last stage, done. */
    if (stage <= SAVEFILE_STAGE_RENAMED)
        assert_true(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
}

static void interrupted_saves(void **state)
{
    char dir[] = "/tmp/evsim-save-XXXXXX", path[256];
    static const char old_text[] = "evsim-recording 1\nthe old drive, whole\nend\n";
    char new_text[8192];

    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/drive.evrec", dir);
    memset(new_text, 'x', sizeof new_text - 2);
    memcpy(new_text, "evsim-recording 1\n", 18);
    new_text[sizeof new_text - 2] = '\n';
    new_text[sizeof new_text - 1] = '\0';
    for (int stage = 0; stage <= SAVEFILE_STAGE_RENAMED + 1; stage++) {
        FILE *f = fopen(path, "w");
        char *got;

        assert_non_null(f);
        fputs(old_text, f);
        fclose(f);
        save_killed(path, new_text, stage);
        got = slurp(path);
        if (stage < SAVEFILE_STAGE_RENAMED)
            assert_string_equal(got, old_text);
        else
            assert_string_equal(got, new_text);
        free(got);
        /* Nothing else is left but in the instant between naming the
         * temporary and renaming it; the next save there removes that. */
        assert_int_equal(entries(dir), stage == SAVEFILE_STAGE_NAMED ? 2 : 1);
    }
    {
        struct savefile sf;
        const char *why;
        struct stat st;
        mode_t mask = umask(022);

        assert_int_equal(savefile_open(&sf, path, &why), 0);
        fputs(old_text, sf.f);
        assert_int_equal(savefile_commit(&sf, &why), 0);
        umask(mask);
        assert_int_equal(entries(dir), 1);
        assert_int_equal(stat(path, &st), 0);
        assert_int_equal(st.st_mode & 0777, 0644);
    }
    /* What a killed save leaves is its temporary, never the file itself. */
    {
        char cmd[512];

        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        assert_int_equal(system(cmd), 0);
    }
}

static const char good[] =
    "evsim-recording 1\n"
    "version 0.1.0\n"
    "kind drive\n"
    "deck-name t.deck\n"
    "option --schedule\n"
    "option j227a-b\n"
    "step 0.125\n"
    "deck 2\n"
    "[vehicle]\n"
    "# a comment line of the deck, kept\n"
    "events 3\n"
    "0 0.000 pedal 3\n"
    "40 5.000 driver micro 2\n"
    "80 10.000 clutch -1\n"
    "result 576 72 0.5 0.1 1.25 00000000000000ff\n"
    "end\n";

static void reads_back(void **state)
{
    struct recording r;
    char err[600];
    FILE *f;
    char *buf;
    size_t len;

    (void)state;
    assert_int_equal(parse_text(good, strlen(good), "g", &r, err, sizeof err), 0);
    assert_int_equal(r.kind, RECORDING_DRIVE);
    assert_int_equal(r.argc, 2);
    assert_string_equal(r.argv[1], "j227a-b");
    ENSURE_NEAR(r.dt, 0.125, 0.0);
    assert_string_equal(r.deck_text, "[vehicle]\n# a comment line of the deck, kept\n");
    assert_int_equal(r.n_events, 3);
    assert_int_equal(r.events[1].kind, EVENT_DRIVER);
    assert_ptr_equal(r.events[1].driver, sim_driver_class_find("micro"));
    assert_int_equal(r.events[1].a, 2);
    assert_int_equal(r.events[2].a, -1);
    assert_true(r.has_result);
    assert_int_equal(r.result.increments, 576);
    assert_true(r.result.trace_hash == 0xff);
    /* Written out, it reads back the same. */
    f = open_memstream(&buf, &len);
    assert_int_equal(recording_write(f, &r), 0);
    fclose(f);
    {
        struct recording r2;

        assert_int_equal(parse_text(buf, len, "w", &r2, err, sizeof err), 0);
        assert_int_equal(r2.n_events, 3);
        assert_string_equal(r2.deck_text, r.deck_text);
        assert_true(recording_same_result(&r.result, &r2.result));
        recording_free(&r2);
    }
    free(buf);
    recording_free(&r);
}

/* Names that would break their lines (a newline in a deck's file name, a
 * backslash) are written escaped, in format 3, and read back as they were;
 * a recording without them stays in the format older evsims read. */
static void names_escaped(void **state)
{
    struct recording r, r2;
    char err[600], *buf;
    size_t len;
    FILE *f;

    (void)state;
    assert_int_equal(parse_text(good, strlen(good), "g", &r, err, sizeof err), 0);
    assert_int_equal(recording_format_of(&r), 1);
    snprintf(r.deck_name, sizeof r.deck_name, "odd\nname\\x\r.deck");
    free(r.argv[1]);
    r.argv[1] = strdup("sched\tule\x01\n");
    assert_non_null(r.argv[1]);
    assert_int_equal(recording_format_of(&r), 3);
    f = open_memstream(&buf, &len);
    assert_int_equal(recording_write(f, &r), 0);
    fclose(f);
    assert_non_null(strstr(buf, "evsim-recording 3\n"));
    assert_non_null(strstr(buf, "\ndeck-name odd\\nname\\\\x\\r.deck\n"));
    assert_non_null(strstr(buf, "\noption sched\\tule\\x01\\n\n"));
    if (parse_text(buf, len, "w", &r2, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_string_equal(r2.deck_name, r.deck_name);
    assert_string_equal(r2.argv[1], r.argv[1]);
    assert_int_equal(r2.n_events, 3);
    recording_free(&r2);
    free(buf);
    recording_free(&r);
}

/* Each way a recording goes wrong, with the line and what was expected. */
static void refuses_bad(void **state)
{
    static const struct {
        const char *from, *to;       /* replace in the good recording */
        const char *expect;
    } cases[] = {
        { "evsim-recording 1", "evsim-recordng 1", "g:1: not an evsim recording" },
        { "evsim-recording 1", "evsim-recording 9", "g:1: format 9 is newer" },
        { "kind drive", "kind walk", "g:3: kind 'walk': expected drive or run" },
        { "step 0.125", "step fast", "g:7: expected 'step SECONDS'" },
        { "40 5.000 driver micro 2", "40 5.000 driver pilot 2", "g:13: driver 'pilot': expected you" },
        { "0 0.000 pedal 3", "0 0.000 pedal", "g:12: an event: expected" },
        { "0 0.000 pedal 3", "0 pedal 3", "g:12: an event: expected" },
        { "80 10.000 clutch -1", "30 3.750 clutch -1", "g:14: events must be in order" },
        { "events 3", "events 5", "g:15: an event: expected" },
        { "result 576 72 0.5 0.1 1.25 00000000000000ff", "result 576 72 x 0.1 1.25 ff",
          "g:15: result: expected" },
        { "end\n", "", "g:15: the file ends before 'end' (is it cut short?)" },
        { "deck 2", "deck 40", "g:8: deck: 40, but the file has only 8 lines after this one" },
        /* Every count against the format's limits and the file's lines,
         * before anything is allocated; the step within --step's range. */
        { "step 0.125", "step 1e-9", "g:7: expected 'step SECONDS' (0.001 to 10)" },
        { "step 0.125", "step 11", "g:7: expected 'step SECONDS' (0.001 to 10)" },
        { "events 3", "events 2147483648",
          "g:11: events: 2147483648 is more than a recording holds (16777216 at most)" },
        { "events 3", "events 99999999999999999999", "g:11: expected 'events N'" },
        { "events 3", "events 2147483647",
          "g:11: events: 2147483647 is more than a recording holds (16777216 at most)" },
        { "events 3", "events 16777216",
          "g:11: events: 16777216, but the file has only 5 lines after this one" },
        { "deck 2", "deck 2147483647", "g:8: deck: 2147483647 is more than a recording holds" },
        { "events 3", "schedule 2147483647 x\nevents 3",
          "g:11: schedule: 2147483647 is more than a recording holds (2000000 at most)" },
        { "events 3", "schedule 1000000 x\nevents 3",
          "g:11: schedule: 1000000, but the file has only 6 lines after this one" },
        /* Format 3's escapes: only the four and \xHH, never a NUL. */
        { "evsim-recording 1\nversion 0.1.0\nkind drive\ndeck-name t.deck",
          "evsim-recording 3\nversion 0.1.0\nkind drive\ndeck-name t\\q.deck",
          "g:4: deck-name: an escape that is not one" },
        { "evsim-recording 1\nversion 0.1.0\nkind drive\ndeck-name t.deck",
          "evsim-recording 3\nversion 0.1.0\nkind drive\ndeck-name t\\x00.deck",
          "g:4: deck-name: an escape that is not one" },
    };
    char text[2048], err[600];

    (void)state;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const char *at = strstr(good, cases[i].from);
        struct recording r;
        size_t pre;

        assert_non_null(at);
        pre = (size_t)(at - good);
        snprintf(text, sizeof text, "%.*s%s%s", (int)pre, good, cases[i].to,
                 at + strlen(cases[i].from));
        assert_int_equal(parse_text(text, strlen(text), "g", &r, err, sizeof err), -1);
        if (strstr(err, cases[i].expect) == NULL)
            fail_msg("case %zu: got '%s', expected '%s'", i, err, cases[i].expect);
    }
    /* Cut short anywhere, it is refused, never half read. */
    for (size_t n = 0; n < strlen(good) - 4; n += 7) {
        struct recording r;

        assert_int_equal(parse_text(good, n, "g", &r, err, sizeof err), -1);
    }
    {
        struct recording r;
        static const char bin[] = "evsim-recording 1\n\0\1\2";

        assert_int_equal(parse_text(bin, sizeof bin, "b", &r, err, sizeof err), -1);
        assert_non_null(strstr(err, "not a text file"));
    }
}

/* A journal read back: its events, how far it got, and a last line the
 * crash cut short left out. */
static void journal_reads(void **state)
{
    static const char j[] =
        "evsim-journal 1\nversion 0.1.0\nkind drive\ndeck-name t.deck\nstep 0.125\n"
        "deck 1\n[vehicle]\njournal\n0 0 pedal 2\nat 8\n9 1.125 pedal 5\nrestart\n0 0 pedal 1\n"
        "at 30\n31 3.875 driver lqr 3\nat 64\n70 8.75 pedal";
    struct recording r;
    long at;
    char err[600];

    (void)state;
    assert_int_equal(parse_journal_text(j, strlen(j), "j", &r, &at, err, sizeof err), 0);
    assert_int_equal(r.n_events, 2);   /* after the restart: pedal 1, driver lqr 3 */
    assert_int_equal(r.events[0].a, 1);
    assert_ptr_equal(r.events[1].driver, sim_driver_class_find("lqr"));
    assert_int_equal(r.events[1].a, 3);
    assert_int_equal(at, 64);
    recording_free(&r);
}

/* A path that is a pipe (or a device: /dev/null, /dev/stdout) is written to
 * as it is: the save's text comes out of the pipe, and the pipe is still a
 * pipe after it, not a file renamed over it.  Checking it first does not wait
 * for a reader. */
static void into_a_pipe(void **state)
{
    char dir[] = "/tmp/evsim-pipe-XXXXXX", path[64], got[64] = { 0 };
    struct savefile sf;
    struct stat st;
    const char *why = NULL;
    int reader;

    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/p", dir);
    assert_int_equal(mkfifo(path, 0600), 0);
    assert_int_equal(savefile_check(path, &why), 0);
    reader = open(path, O_RDONLY | O_NONBLOCK);
    assert_true(reader >= 0);
    assert_int_equal(savefile_open(&sf, path, &why), 0);
    fputs("time_s,speed_kmh\n", sf.f);
    assert_int_equal(savefile_commit(&sf, &why), 0);
    assert_int_equal(read(reader, got, sizeof got - 1), 17);
    assert_string_equal(got, "time_s,speed_kmh\n");
    assert_int_equal(stat(path, &st), 0);
    assert_true(S_ISFIFO(st.st_mode));
    close(reader);
    unlink(path);
    rmdir(dir);
}

/* A symbolic link to a file stays a link: the file it names is replaced. */
static void through_a_link(void **state)
{
    char dir[] = "/tmp/evsim-link-XXXXXX", target[64], link[64];
    struct savefile sf;
    struct stat st;
    const char *why = NULL;
    char *text;

    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(target, sizeof target, "%s/run.csv", dir);
    snprintf(link, sizeof link, "%s/latest.csv", dir);
    write_file(target, "old\n");
    assert_int_equal(symlink("run.csv", link), 0);
    assert_int_equal(savefile_open(&sf, link, &why), 0);
    fputs("new\n", sf.f);
    assert_int_equal(savefile_commit(&sf, &why), 0);
    assert_int_equal(lstat(link, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    text = slurp(target);
    assert_string_equal(text, "new\n");
    free(text);
    unlink(link);
    unlink(target);
    rmdir(dir);
}

/* /proc/self/fd/N (what /dev/stdout is a link to) is written through, after
 * what the descriptor has written already: the file a shell redirected to
 * keeps its inode and gets both, where a rename would have put a new file
 * in the link's place and the descriptor's file would have got nothing. */
static void through_a_descriptor(void **state)
{
    char dir[] = "/tmp/evsim-fd-XXXXXX", file[64], alias[64];
    struct savefile sf;
    struct stat before, after;
    const char *why = NULL;
    char *text;
    int fd;

    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(file, sizeof file, "%s/out", dir);
    fd = open(file, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    assert_true(fd >= 0);
    assert_int_equal(write(fd, "report\n", 7), 7);
    assert_int_equal(fstat(fd, &before), 0);
    snprintf(alias, sizeof alias, "/proc/self/fd/%d", fd);
    assert_int_equal(savefile_check(alias, &why), 0);
    assert_int_equal(savefile_open(&sf, alias, &why), 0);
    fputs("time_s\n", sf.f);
    assert_int_equal(savefile_commit(&sf, &why), 0);
    assert_int_equal(stat(file, &after), 0);
    assert_true(before.st_ino == after.st_ino);
    text = slurp(file);
    assert_string_equal(text, "report\ntime_s\n");
    free(text);
    close(fd);
    unlink(file);
    rmdir(dir);
}

/* A pipe nobody reads is refused at once, not waited on; a link that leads
 * nowhere is refused and stays a link. */
static void refuses_nowhere(void **state)
{
    char dir[] = "/tmp/evsim-nowhere-XXXXXX", fifo[64], link[64];
    struct savefile sf;
    struct stat st;
    const char *why = NULL;

    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(fifo, sizeof fifo, "%s/p", dir);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    assert_int_equal(savefile_open(&sf, fifo, &why), -1);
    assert_string_equal(why, "no process is reading it");
    snprintf(link, sizeof link, "%s/l", dir);
    assert_int_equal(symlink("no-such-dir/x.csv", link), 0);
    assert_int_equal(savefile_open(&sf, link, &why), -1);
    assert_string_equal(why, "it is a link to nothing");
    assert_int_equal(lstat(link, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    unlink(fifo);
    unlink(link);
    rmdir(dir);
}

/* The standard output by another name (a link to /proc/self/fd/1, as
 * /dev/stdout is) is written through its own descriptor, after what was
 * printed and not yet flushed: a child's output redirected to a file gets
 * both, in order, and the link stays a link. */
static void through_standard_output(void **state)
{
    char dir[] = "/tmp/evsim-stdout-XXXXXX", file[64], link[64];
    struct stat st;
    char *text;
    pid_t pid;
    int status;

    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(file, sizeof file, "%s/out", dir);
    snprintf(link, sizeof link, "%s/stdout", dir);
    assert_int_equal(symlink("/proc/self/fd/1", link), 0);
    pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        struct savefile sf;
        const char *why;
        int fd = open(file, O_WRONLY | O_CREAT | O_TRUNC, 0600);

        if (fd < 0 || dup2(fd, 1) < 0)
            _exit(3);
        printf("report\n");   /* buffered: the save must flush it first */
        if (savefile_check(link, &why) != 0 || savefile_open(&sf, link, &why) != 0)
            _exit(4);
        fputs("time_s\n", sf.f);
        _exit(savefile_commit(&sf, &why) != 0 ? 5 : fflush(stdout) != 0 ? 6 : 0);
    }
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 0);
    text = slurp(file);
    assert_string_equal(text, "report\ntime_s\n");
    free(text);
    assert_int_equal(lstat(link, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    unlink(link);
    unlink(file);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(interrupted_saves),
        cmocka_unit_test(reads_back),
        cmocka_unit_test(names_escaped),
        cmocka_unit_test(refuses_bad),
        cmocka_unit_test(journal_reads),
        cmocka_unit_test(into_a_pipe),
        cmocka_unit_test(through_a_link),
        cmocka_unit_test(through_a_descriptor),
        cmocka_unit_test(refuses_nowhere),
        cmocka_unit_test(through_standard_output),
    };

    ensure_main();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
