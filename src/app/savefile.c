/* savefile.c - atomic replacement of a file: an unnamed temporary in its
 * directory (O_TMPFILE), written and synced, then given a name and renamed
 * over the file.  A save killed before it is named leaves nothing behind;
 * one killed in the instant between naming and renaming leaves a temporary
 * named for its process, which the next save in that place removes.  Where
 * the filesystem has no O_TMPFILE, the temporary is named from the start. */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "savefile.h"

static void (*stage_hook)(int stage);

void savefile_set_stage_hook(void (*hook)(int stage))
{
    stage_hook = hook;
}

static void stage(int n)
{
    if (stage_hook != NULL)
        stage_hook(n);
}

/* The directory path is in ("." for a bare name), and the name itself. */
static void split_path(const char *path, char *dir, size_t size, const char **base)
{
    const char *slash = strrchr(path, '/');

    if (slash == NULL) {
        snprintf(dir, size, ".");
        *base = path;
    } else if (slash == path) {
        snprintf(dir, size, "/");
        *base = slash + 1;
    } else {
        snprintf(dir, size, "%.*s", (int)(slash - path), path);
        *base = slash + 1;
    }
}

/* Temporaries of saves to path whose process is gone: "NAME.tmp-PID-X". */
static void remove_stale(const char *dir, const char *base)
{
    size_t n = strlen(base);
    DIR *d = opendir(dir);
    struct dirent *e;

    if (d == NULL)
        return;
    while ((e = readdir(d)) != NULL) {
        char *end, full[4096 + 256];
        long pid;

        if (strncmp(e->d_name, base, n) != 0 || strncmp(e->d_name + n, ".tmp-", 5) != 0)
            continue;
        pid = strtol(e->d_name + n + 5, &end, 10);
        if (end == e->d_name + n + 5 || *end != '-' || pid <= 0 || pid == (long)getpid())
            continue;
        if (kill((pid_t)pid, 0) == 0 || errno != ESRCH)
            continue;   /* a live save's, or not ours to judge */
        snprintf(full, sizeof full, "%s/%s", dir, e->d_name);
        unlink(full);
    }
    closedir(d);
}

/* A name for the temporary beside path, for this process: "PATH.tmp-PID-N". */
static void temp_name(struct savefile *s, unsigned n)
{
    snprintf(s->tmp, sizeof s->tmp, "%s.tmp-%ld-%u", s->path, (long)getpid(), n);
}

/* The named temporary, where there is no O_TMPFILE: a fresh name, mode by
 * the umask.  The fd, or -1. */
static int open_named(struct savefile *s)
{
    for (unsigned n = 0; n < 100; n++) {
        int fd;

        temp_name(s, n);
        fd = open(s->tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    return -1;
}

/* Which of this process's standard output and error path is the file of,
 * however it is named (/dev/stdout, a link to it, the file the shell
 * redirected to), or -1.  Writing such a path through its own descriptor
 * keeps one position in it: opened again, what the descriptor wrote and
 * what the save writes would overwrite each other. */
int savefile_descriptor(const char *path)
{
    struct stat p, d;

    if (stat(path, &p) != 0)
        return -1;
    for (int fd = 1; fd <= 2; fd++) {
        if (fstat(fd, &d) == 0 && d.st_dev == p.st_dev && d.st_ino == p.st_ino)
            return fd;
    }
    return -1;
}

/* Is path another name for an open descriptor (/dev/fd/N, /proc/self/fd/N)?
 * A file renamed over it would take the place of the link, and what was
 * written would not reach the descriptor. */
static bool names_a_descriptor(const char *path)
{
    return strncmp(path, "/dev/fd/", 8) == 0
           || (strncmp(path, "/proc/", 6) == 0 && strstr(path, "/fd/") != NULL);
}

/* Is path something other than a file or a directory: a device, a pipe, a
 * socket, or a descriptor?  Renaming a file over it would put a file where
 * it was (over /dev/null, as root), so it is written to instead. */
static bool is_special(const char *path)
{
    struct stat st;

    if (savefile_descriptor(path) >= 0)
        return true;
    if (stat(path, &st) != 0)
        return false;
    return (!S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) || names_a_descriptor(path);
}

/* A device, a pipe or a descriptor, written as it is: the standard output or
 * error through their own descriptor, what the program has written to it
 * first; anything else opened at its end.  A pipe nobody reads is refused
 * rather than waited on. */
static int open_direct(struct savefile *s, const char **why)
{
    int own = savefile_descriptor(s->path), fd;

    if (own >= 0) {
        fflush(own == 1 ? stdout : stderr);
        fd = fcntl(own, F_DUPFD_CLOEXEC, 3);
    } else {
        fd = open(s->path, O_WRONLY | O_APPEND | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0 && errno == ENXIO) {
            *why = "no process is reading it";
            return -1;
        }
        if (fd >= 0 && fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK) != 0) {
            close(fd);
            fd = -1;
        }
    }
    if (fd < 0 || (s->f = fdopen(fd, "a")) == NULL) {
        *why = strerror(errno);
        if (fd >= 0)
            close(fd);
        return -1;
    }
    s->direct = 1;
    stage(SAVEFILE_STAGE_OPENED);
    return 0;
}

/* Why the new file could not be made beside the old one (errno err), in
 * words that say why the path cannot be written: /proc/version is there,
 * but its directory takes no new file, which strerror alone ("No such file
 * or directory") hides.  A thread's own text. */
static const char *no_new_file(const struct savefile *s, int err)
{
    static _Thread_local char text[sizeof s->dir + 200];
    struct stat st;

    if (stat(s->dir, &st) != 0)
        snprintf(text, sizeof text, "no directory %s (%s)", s->dir, strerror(errno));
    else
        snprintf(text, sizeof text,
                 "a file is saved by writing a new one beside it, and %s takes none (%s)",
                 s->dir, strerror(err));
    return text;
}

/* A symbolic link to a file is kept: the file it names is the one replaced.
 * The path to save to, into out (path itself if it is no link); -1 with errno
 * for a link that leads nowhere (to a closed descriptor, a missing
 * directory, itself), which is not replaced by a file either. */
static int through_links(const char *path, char *out, size_t size)
{
    struct stat st;
    char *real;

    if (lstat(path, &st) != 0 || !S_ISLNK(st.st_mode)) {
        snprintf(out, size, "%s", path);
        return 0;
    }
    real = realpath(path, NULL);
    if (real == NULL)
        return -1;
    snprintf(out, size, "%s", real);
    free(real);
    return 0;
}

int savefile_open(struct savefile *s, const char *path, const char **why)
{
    const char *base;
    int fd;

    memset(s, 0, sizeof *s);
    if (strlen(path) >= sizeof s->path) {
        *why = "path too long";
        return -1;
    }
    snprintf(s->path, sizeof s->path, "%s", path);
    if (is_special(path))
        return open_direct(s, why);
    if (through_links(path, s->path, sizeof s->path) != 0) {
        *why = errno == ENOENT ? "it is a link to nothing" : strerror(errno);
        return -1;
    }
    path = s->path;
    split_path(path, s->dir, sizeof s->dir, &base);
    remove_stale(s->dir, base);
    /* The mode is the umask's, as for any file the user makes. */
    fd = open(s->dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
        fd = open_named(s);
    } else if (fd >= 0) {
        s->unnamed = 1;
    }
    if (fd < 0) {
        *why = no_new_file(s, errno);
        s->tmp[0] = '\0';
        return -1;
    }
    s->f = fdopen(fd, "w");
    if (s->f == NULL) {
        *why = strerror(errno);
        close(fd);
        savefile_abort(s);
        return -1;
    }
    stage(SAVEFILE_STAGE_OPENED);
    return 0;
}

/* The unnamed temporary given its name beside path.  0, or -1. */
static int name_it(struct savefile *s)
{
    char proc[64];

    snprintf(proc, sizeof proc, "/proc/self/fd/%d", fileno(s->f));
    for (unsigned n = 0; n < 100; n++) {
        temp_name(s, n);
        if (linkat(fileno(s->f), "", AT_FDCWD, s->tmp, AT_EMPTY_PATH) == 0
            || linkat(AT_FDCWD, proc, AT_FDCWD, s->tmp, AT_SYMLINK_FOLLOW) == 0)
            return 0;
        if (errno != EEXIST)
            break;
    }
    s->tmp[0] = '\0';
    return -1;
}

int savefile_commit(struct savefile *s, const char **why)
{
    int dfd;

    stage(SAVEFILE_STAGE_WRITTEN);
    errno = 0;
    if (s->direct) {
        /* Nothing to sync or rename: what was written has gone where it goes. */
        int bad = fflush(s->f) != 0 || ferror(s->f);

        bad |= fclose(s->f) != 0;
        s->f = NULL;
        if (bad) {
            *why = strerror(errno != 0 ? errno : EIO);
            return -1;
        }
        return 0;
    }
    if (fflush(s->f) != 0 || ferror(s->f) || fsync(fileno(s->f)) != 0) {
        *why = strerror(errno != 0 ? errno : EIO);
        savefile_abort(s);
        return -1;
    }
    stage(SAVEFILE_STAGE_SYNCED);
    if (s->unnamed && name_it(s) != 0) {
        *why = strerror(errno);
        savefile_abort(s);
        return -1;
    }
    stage(SAVEFILE_STAGE_NAMED);
    if (fclose(s->f) != 0) {
        s->f = NULL;
        *why = strerror(errno);
        savefile_abort(s);
        return -1;
    }
    s->f = NULL;
    if (rename(s->tmp, s->path) != 0) {
        *why = strerror(errno);
        savefile_abort(s);
        return -1;
    }
    s->tmp[0] = '\0';
    stage(SAVEFILE_STAGE_RENAMED);
    /* The rename itself reaches the disk with the directory. */
    dfd = open(s->dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        fsync(dfd);
        close(dfd);
    }
    return 0;
}

void savefile_abort(struct savefile *s)
{
    if (s->f != NULL) {
        fclose(s->f);
        s->f = NULL;
    }
    if (s->tmp[0] != '\0')
        unlink(s->tmp);
    s->tmp[0] = '\0';
}

int savefile_check(const char *path, const char **why)
{
    struct savefile s;
    struct stat st;

    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        *why = "is a directory";
        return -1;
    }
    if (savefile_descriptor(path) >= 0)
        return 0;   /* open already, and written through */
    /* Opening a pipe to write waits for its reader: ask instead. */
    if (is_special(path)) {
        if (access(path, W_OK) != 0) {
            *why = strerror(errno);
            return -1;
        }
        return 0;
    }
    if (savefile_open(&s, path, why) != 0)
        return -1;
    savefile_abort(&s);
    return 0;
}
