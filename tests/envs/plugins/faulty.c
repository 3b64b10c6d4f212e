/* A one-value counter environment with one fault chosen at compile time
 * (-DFAULT_...), for the loader's tests (tests/envs/plugin_loader_test.cc):
 * every way a plugin can misbehave must become an error naming it. Without
 * a fault it is a correct plugin: the observation is the step count, the
 * episode ends at step 5 with reward 1.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ponder_env_plugin.h"

struct ponder_env {
  int32_t count;
};

static const double kLow[1] = {0.0};
static const double kHigh[1] = {5.0};

static ponder_env* counter_create(const char* options,
                                  ponder_env_error* error) {
#ifdef FAULT_CREATE
  ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT, "no, not with '%s'",
                  options);
  return NULL;
#else
  return calloc(1, sizeof(ponder_env));
#endif
}

static void counter_destroy(ponder_env* env) { free(env); }

static int32_t counter_describe(const ponder_env* env, ponder_env_spec* spec,
                                ponder_env_error* error) {
#ifdef FAULT_OBSERVATION_SIZE
  spec->observation_size = 0;
#else
  spec->observation_size = 1;
#endif
  spec->num_actions = 2;
  spec->time_limit = 10;
  spec->reward_low = 0.0;
#ifdef FAULT_REWARD_RANGE
  spec->reward_high = INFINITY;
#else
  spec->reward_high = 1.0;
#endif
  spec->observation_low = kLow;
  spec->observation_high = kHigh;
  spec->state_size = 0;
  spec->diagnostics_count = 0;
  spec->diagnostic_names = NULL;
  return PONDER_ENV_OK;
}

static int32_t counter_reset(ponder_env* env, uint64_t seed,
                             ponder_env_error* error) {
#ifdef FAULT_RESET
  return ponder_env_fail(error, PONDER_ENV_ERROR, "the reset broke");
#else
  env->count = 0;
  return PONDER_ENV_OK;
#endif
}

#ifndef FAULT_NO_STEP
static int32_t counter_step(ponder_env* env, int32_t action, double* reward,
                            int32_t* terminated, ponder_env_error* error) {
#ifdef FAULT_STEP
  return ponder_env_fail(error, 42, "the step broke at %d", env->count);
#else
  env->count += 1;
  *terminated = env->count == 5;
#ifdef FAULT_REWARD
  *reward = 2.0;
#else
  *reward = *terminated ? 1.0 : 0.0;
#endif
#ifdef FAULT_TERMINATED
  *terminated = 7;
#endif
  return PONDER_ENV_OK;
#endif
}
#endif

static int32_t counter_observe(const ponder_env* env, double* out, int32_t size,
                               ponder_env_error* error) {
#ifdef FAULT_NAN
  out[0] = env->count == 2 ? NAN : env->count;
#else
  out[0] = env->count;
#endif
  return PONDER_ENV_OK;
}

static int32_t counter_save(const ponder_env* env, void* buffer,
                            size_t capacity, size_t* size,
                            ponder_env_error* error) {
#ifdef FAULT_SAVE_SIZE
  *size = capacity + 1; /* claims to have written past the buffer */
  return PONDER_ENV_OK;
#else
  *size = sizeof(env->count);
  if (capacity < *size) return PONDER_ENV_BUFFER_TOO_SMALL;
  memcpy(buffer, &env->count, sizeof(env->count));
  return PONDER_ENV_OK;
#endif
}

static int32_t counter_restore(ponder_env* env, const void* bytes, size_t size,
                               ponder_env_error* error) {
  if (size != sizeof(env->count)) {
    return ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT, "size %zu",
                           size);
  }
  memcpy(&env->count, bytes, sizeof(env->count));
  return PONDER_ENV_OK;
}

static const ponder_env_api kApi = {
#ifdef FAULT_ABI_VERSION
    99,
#else
    PONDER_ENV_ABI_VERSION,
#endif
    sizeof(ponder_env_api),
    "counter",
    counter_create,
    counter_destroy,
    counter_describe,
    counter_reset,
    NULL,
#ifdef FAULT_NO_STEP
    NULL,
#else
    counter_step,
#endif
    counter_observe,
    counter_save,
    counter_restore,
    NULL};

#ifndef FAULT_NO_ENTRY
PONDER_ENV_EXPORT const ponder_env_api* ponder_env_plugin(void) {
  return &kApi;
}
#else
/* Built with hidden visibility, so nothing is exported. */
const ponder_env_api* not_the_entry(void) { return &kApi; }
#endif
