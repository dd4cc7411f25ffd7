#define _GNU_SOURCE
#include "idl_capture.h"

#include <pthread.h>
#include <stdio.h>
#include <unistd.h>

static pthread_mutex_t capture_lock = PTHREAD_MUTEX_INITIALIZER;

static void read_back(FILE* f, char* log, size_t size) {
  size_t n = 0;
  if (size == 0) return;
  rewind(f);
  n = fread(log, 1, size - 1, f);
  log[n] = '\0';
}

idl_retcode_t gpipm_idl_parse_capturing(idl_pstate_t* pstate, const char* text, char* log, size_t size) {
  if (size) log[0] = '\0';
  pthread_mutex_lock(&capture_lock);
  FILE* f = tmpfile();
  const int saved = f ? dup(STDERR_FILENO) : -1;
  if (saved < 0 || dup2(fileno(f), STDERR_FILENO) < 0) {  /* cannot capture: libidl prints as it would anyway */
    if (saved >= 0) close(saved);
    if (f) fclose(f);
    pthread_mutex_unlock(&capture_lock);
    return idl_parse_string(pstate, text);
  }
  const idl_retcode_t rc = idl_parse_string(pstate, text);
  fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  read_back(f, log, size);
  fclose(f);
  pthread_mutex_unlock(&capture_lock);
  return rc;
}
