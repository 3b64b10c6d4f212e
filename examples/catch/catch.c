/* bsuite's Catch as a Ponder environment plugin: a ball falls down a grid of
 * `rows` x `columns` cells (10 x 5 by default), one row per step, from a
 * random column of the top row; a paddle on the bottom row moves left (action
 * 0), stays (1) or moves right (2). When the ball reaches the bottom row the
 * episode ends with reward +1 if the paddle is under it and -1 if not; every
 * other step earns 0. An episode is rows - 1 steps.
 *
 * Observation: the grid, flattened row by row (rows * columns values): 1 at
 * the ball's cell and at the paddle's, 0 elsewhere. Options (--env_options):
 * rows=R,columns=C. State for reset_to (`ponder rollout --init_state`):
 * ball_row,ball_column,paddle_column. reset(seed) puts the ball in column
 * splitmix64(seed) % columns and the paddle in the middle column.
 *
 * Build: cc -std=c99 -O2 -fPIC -shared -I PONDER/include catch.c -o catch.so
 * (docs/environments.md); run: ponder run --env=plugin:./catch.so ...
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ponder_env_plugin.h"

/* The column the paddle starts in; -1 is the middle one. */
#ifndef CATCH_PADDLE_START
#define CATCH_PADDLE_START (-1)
#endif

enum { kMaxSide = 64 };

struct ponder_env {
  int32_t rows;
  int32_t columns;
  int32_t ball_row;
  int32_t ball_column;
  int32_t paddle_column;
  double* low; /* the observation's bounds: 0 and 1 everywhere */
  double* high;
};

static const char* const kDiagnosticNames[] = {"ball_row", "ball_column",
                                               "paddle_column"};

static int32_t paddle_start(int32_t columns) {
  if (CATCH_PADDLE_START < 0) return columns / 2;
  return CATCH_PADDLE_START < columns ? CATCH_PADDLE_START : columns - 1;
}

static uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/* Reads "rows=R,columns=C" (either, both or neither) into env. */
static int32_t parse_options(const char* options, ponder_env* env,
                             ponder_env_error* error) {
  const char* p = options;
  while (*p != '\0') {
    char key[16];
    int value = 0;
    int used = 0;
    if (sscanf(p, "%15[a-z]=%d%n", key, &value, &used) != 2) {
      return ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT,
                             "options '%s': expected rows=R,columns=C",
                             options);
    }
    if (value < 2 || value > kMaxSide) {
      return ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT,
                             "option %s=%d: expected 2 to %d", key, value,
                             kMaxSide);
    }
    if (strcmp(key, "rows") == 0) {
      env->rows = value;
    } else if (strcmp(key, "columns") == 0) {
      env->columns = value;
    } else {
      return ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT,
                             "no option '%s' (rows, columns)", key);
    }
    p += used;
    if (*p == ',') ++p;
  }
  return PONDER_ENV_OK;
}

static void catch_destroy(ponder_env* env) {
  if (env == NULL) return;
  free(env->low);
  free(env->high);
  free(env);
}

static ponder_env* catch_create(const char* options, ponder_env_error* error) {
  ponder_env* env = calloc(1, sizeof(ponder_env));
  if (env == NULL) {
    ponder_env_fail(error, PONDER_ENV_ERROR, "out of memory");
    return NULL;
  }
  env->rows = 10;
  env->columns = 5;
  if (parse_options(options, env, error) != PONDER_ENV_OK) {
    catch_destroy(env);
    return NULL;
  }
  const size_t cells = (size_t)env->rows * (size_t)env->columns;
  env->low = calloc(cells, sizeof(double));
  env->high = calloc(cells, sizeof(double));
  if (env->low == NULL || env->high == NULL) {
    catch_destroy(env);
    ponder_env_fail(error, PONDER_ENV_ERROR, "out of memory");
    return NULL;
  }
  for (size_t i = 0; i < cells; ++i) env->high[i] = 1.0;
  env->paddle_column = paddle_start(env->columns);
  return env;
}

static int32_t catch_describe(const ponder_env* env, ponder_env_spec* spec,
                              ponder_env_error* error) {
  spec->observation_size = env->rows * env->columns;
  spec->num_actions = 3;
  spec->time_limit = env->rows; /* never reached: the ball lands first */
  spec->reward_low = -1.0;
  spec->reward_high = 1.0;
  spec->observation_low = env->low;
  spec->observation_high = env->high;
  spec->state_size = 3;
  spec->diagnostics_count = 3;
  spec->diagnostic_names = kDiagnosticNames;
  return PONDER_ENV_OK;
}

static int32_t catch_reset(ponder_env* env, uint64_t seed,
                           ponder_env_error* error) {
  env->ball_row = 0;
  env->ball_column = (int32_t)(splitmix64(seed) % (uint64_t)env->columns);
  env->paddle_column = paddle_start(env->columns);
  return PONDER_ENV_OK;
}

/* The state's three values must be whole numbers inside the grid, the ball
 * above the bottom row. */
static int32_t check_state(const ponder_env* env, const int32_t state[3],
                           ponder_env_error* error) {
  if (state[0] < 0 || state[0] >= env->rows - 1 || state[1] < 0 ||
      state[1] >= env->columns || state[2] < 0 || state[2] >= env->columns) {
    return ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT,
                           "state (%d, %d, %d) is outside the %d x %d grid "
                           "(the ball above the bottom row)",
                           state[0], state[1], state[2], env->rows,
                           env->columns);
  }
  return PONDER_ENV_OK;
}

static int32_t catch_reset_to(ponder_env* env, const double* values,
                              int32_t size, ponder_env_error* error) {
  int32_t state[3];
  for (int i = 0; i < 3; ++i) {
    if (values[i] != floor(values[i]) || fabs(values[i]) > kMaxSide) {
      return ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT,
                             "state value %d (%g) is not a cell index", i,
                             values[i]);
    }
    state[i] = (int32_t)values[i];
  }
  int32_t code = check_state(env, state, error);
  if (code != PONDER_ENV_OK) return code;
  env->ball_row = state[0];
  env->ball_column = state[1];
  env->paddle_column = state[2];
  return PONDER_ENV_OK;
}

static int32_t catch_step(ponder_env* env, int32_t action, double* reward,
                          int32_t* terminated, ponder_env_error* error) {
  int32_t paddle = env->paddle_column + action - 1;
  if (paddle < 0) paddle = 0;
  if (paddle >= env->columns) paddle = env->columns - 1;
  env->paddle_column = paddle;
  env->ball_row += 1;
  *terminated = env->ball_row == env->rows - 1;
  *reward = !*terminated                             ? 0.0
            : env->ball_column == env->paddle_column ? 1.0
                                                     : -1.0;
  return PONDER_ENV_OK;
}

static int32_t catch_observe(const ponder_env* env, double* out, int32_t size,
                             ponder_env_error* error) {
  memset(out, 0, (size_t)size * sizeof(double));
  out[env->ball_row * env->columns + env->ball_column] = 1.0;
  out[(env->rows - 1) * env->columns + env->paddle_column] = 1.0;
  return PONDER_ENV_OK;
}

static int32_t catch_save(const ponder_env* env, void* buffer, size_t capacity,
                          size_t* size, ponder_env_error* error) {
  const int32_t state[3] = {env->ball_row, env->ball_column,
                            env->paddle_column};
  *size = sizeof(state);
  if (capacity < sizeof(state)) return PONDER_ENV_BUFFER_TOO_SMALL;
  memcpy(buffer, state, sizeof(state));
  return PONDER_ENV_OK;
}

static int32_t catch_restore(ponder_env* env, const void* bytes, size_t size,
                             ponder_env_error* error) {
  int32_t state[3];
  if (size != sizeof(state)) {
    return ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT,
                           "a state is %zu bytes, not %zu", sizeof(state),
                           size);
  }
  memcpy(state, bytes, sizeof(state));
  /* A saved state may have the ball on the bottom row (the episode's end). */
  const int32_t landed = state[0] == env->rows - 1;
  const int32_t checked[3] = {landed ? 0 : state[0], state[1], state[2]};
  int32_t code = check_state(env, checked, error);
  if (code != PONDER_ENV_OK) return code;
  env->ball_row = state[0];
  env->ball_column = state[1];
  env->paddle_column = state[2];
  return PONDER_ENV_OK;
}

static int32_t catch_diagnostics(const ponder_env* env, double* values,
                                 int32_t count, ponder_env_error* error) {
  values[0] = env->ball_row;
  values[1] = env->ball_column;
  values[2] = env->paddle_column;
  return PONDER_ENV_OK;
}

static const ponder_env_api kCatchApi = {PONDER_ENV_ABI_VERSION,
                                         sizeof(ponder_env_api),
                                         "catch",
                                         catch_create,
                                         catch_destroy,
                                         catch_describe,
                                         catch_reset,
                                         catch_reset_to,
                                         catch_step,
                                         catch_observe,
                                         catch_save,
                                         catch_restore,
                                         catch_diagnostics};

PONDER_ENV_EXPORT const ponder_env_api* ponder_env_plugin(void) {
  return &kCatchApi;
}
