/* LD_PRELOAD shim for tests/cli/partial_outputs.sh: makes one write of a tool fail on purpose, so
 * that the test can see what a failure late in a run leaves behind.
 *   TBC_FAIL_OPEN=TEXT    open()/fopen() of a path containing TEXT for writing fails (EIO)
 *   TBC_FAIL_RENAME=TEXT  rename() onto a path containing TEXT fails (EIO) */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int matches(const char* var, const char* path) {
  const char* t = getenv(var);
  return t && *t && path && strstr(path, t);
}

static int writing_flags(int flags) { return (flags & (O_WRONLY | O_RDWR | O_CREAT)) != 0; }
static int writing_mode(const char* mode) { return mode && (strchr(mode, 'w') || strchr(mode, 'a') || strchr(mode, '+')); }

#define OPEN_LIKE(name)                                                          \
  int name(const char* path, int flags, ...) {                                   \
    static int (*real)(const char*, int, ...) = 0;                               \
    if (!real) real = (int (*)(const char*, int, ...))dlsym(RTLD_NEXT, #name);   \
    mode_t mode = 0;                                                             \
    if (flags & O_CREAT) {                                                       \
      va_list ap;                                                                \
      va_start(ap, flags);                                                       \
      mode = (mode_t)va_arg(ap, int);                                            \
      va_end(ap);                                                                \
    }                                                                            \
    if (writing_flags(flags) && matches("TBC_FAIL_OPEN", path)) {                \
      errno = EIO;                                                               \
      return -1;                                                                 \
    }                                                                            \
    return real(path, flags, mode);                                              \
  }
OPEN_LIKE(open)
OPEN_LIKE(open64)

#define FOPEN_LIKE(name)                                                            \
  FILE* name(const char* path, const char* m) {                                     \
    static FILE* (*real)(const char*, const char*) = 0;                             \
    if (!real) real = (FILE * (*)(const char*, const char*)) dlsym(RTLD_NEXT, #name); \
    if (writing_mode(m) && matches("TBC_FAIL_OPEN", path)) {                        \
      errno = EIO;                                                                  \
      return 0;                                                                     \
    }                                                                               \
    return real(path, m);                                                           \
  }
FOPEN_LIKE(fopen)
FOPEN_LIKE(fopen64)

int rename(const char* from, const char* to) {
  static int (*real)(const char*, const char*) = 0;
  if (!real) real = (int (*)(const char*, const char*))dlsym(RTLD_NEXT, "rename");
  if (matches("TBC_FAIL_RENAME", to)) {
    errno = EIO;
    return -1;
  }
  return real(from, to);
}
