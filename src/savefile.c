/* savefile.c - atomic replacement of a file: temporary, fsync, rename. */
#define _GNU_SOURCE
#include <errno.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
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

int savefile_open(struct savefile *s, const char *path, const char **why)
{
    int fd;
    mode_t mask;

    memset(s, 0, sizeof *s);
    if (strlen(path) + 16 > sizeof s->tmp) {
        *why = "path too long";
        return -1;
    }
    snprintf(s->path, sizeof s->path, "%s", path);
    snprintf(s->tmp, sizeof s->tmp, "%s.tmp-XXXXXX", path);
    fd = mkostemp(s->tmp, O_CLOEXEC);
    if (fd < 0) {
        *why = strerror(errno);
        return -1;
    }
    /* mkstemp's 0600 would outlive the rename: the file gets the umask's
     * mode.  Should that fail, 0600 is the safe side to err on. */
    mask = umask(0);
    umask(mask);
    if (fchmod(fd, 0666 & ~mask) != 0)
        errno = 0;
    s->f = fdopen(fd, "w");
    if (s->f == NULL) {
        *why = strerror(errno);
        close(fd);
        unlink(s->tmp);
        return -1;
    }
    stage(SAVEFILE_STAGE_OPENED);
    return 0;
}

int savefile_commit(struct savefile *s, const char **why)
{
    char dir[4096];
    char *slash;
    int dfd;

    stage(SAVEFILE_STAGE_WRITTEN);
    if (fflush(s->f) != 0 || ferror(s->f) || fsync(fileno(s->f)) != 0) {
        *why = strerror(errno != 0 ? errno : EIO);
        savefile_abort(s);
        return -1;
    }
    if (fclose(s->f) != 0) {
        s->f = NULL;
        *why = strerror(errno);
        unlink(s->tmp);
        return -1;
    }
    s->f = NULL;
    stage(SAVEFILE_STAGE_SYNCED);
    if (rename(s->tmp, s->path) != 0) {
        *why = strerror(errno);
        unlink(s->tmp);
        return -1;
    }
    stage(SAVEFILE_STAGE_RENAMED);
    /* The rename itself reaches the disk with the directory. */
    snprintf(dir, sizeof dir, "%s", s->path);
    slash = strrchr(dir, '/');
    if (slash == NULL)
        snprintf(dir, sizeof dir, ".");
    else if (slash == dir)
        dir[1] = '\0';
    else
        *slash = '\0';
    dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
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
}

int savefile_check(const char *path, const char **why)
{
    struct savefile s;
    struct stat st;

    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        *why = "is a directory";
        return -1;
    }
    if (savefile_open(&s, path, why) != 0)
        return -1;
    savefile_abort(&s);
    return 0;
}
