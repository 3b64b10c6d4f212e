/* The C ABI of a Ponder environment plugin, version 1: the only Ponder file
 * a plugin's author needs (C99, no other Ponder header).
 *
 * A plugin is a shared library that exports one function,
 * ponder_env_plugin(), returning a table of function pointers and the ABI
 * version it was built against. Ponder loads it with
 * `--env=plugin:PATH.so` (options for create() with `--env_options=TEXT`),
 * checks every value it gets back, and turns every failure into an error
 * naming the plugin and the function, never a crash. docs/environments.md
 * walks through writing, building, checking and running one;
 * examples/catch/catch.c is a complete plugin.
 *
 *   #include "ponder_env_plugin.h"
 *   static const ponder_env_api kApi = {
 *       PONDER_ENV_ABI_VERSION, sizeof(ponder_env_api), "catch",
 *       catch_create, catch_destroy, catch_describe, catch_reset,
 *       catch_reset_to, catch_step, catch_observe, catch_save, catch_restore,
 *       catch_diagnostics};
 *   PONDER_ENV_EXPORT const ponder_env_api* ponder_env_plugin(void) {
 *     return &kApi;
 *   }
 *
 * Build: cc -std=c99 -O2 -fPIC -shared -I PONDER/include game.c -o game.so
 *
 * Contract. Every function but create() and destroy() returns PONDER_ENV_OK
 * or an error code, and on error writes a message with ponder_env_fail().
 * The environment is deterministic: reset(seed) gives the same state for
 * the same seed in any instance and process, and restore(save()) gives a
 * state whose every later step, observation and reward are bit-identical
 * (the tree search plans by saving and restoring states). Ponder counts the
 * steps and truncates episodes at the time limit itself, so step() reports
 * only whether the task ended. Instances are used by one thread at a time;
 * several instances may live at once. `ponder check-env` checks a plugin
 * against this contract.
 */
#ifndef PONDER_ENV_PLUGIN_H_
#define PONDER_ENV_PLUGIN_H_

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Ponder loads plugins of exactly this version; a new version changes the
 * table's layout or meaning. */
#define PONDER_ENV_ABI_VERSION 1u
/* The one symbol Ponder looks up. */
#define PONDER_ENV_ENTRY_NAME "ponder_env_plugin"

/* Return codes. */
#define PONDER_ENV_OK 0
#define PONDER_ENV_ERROR 1            /* anything else that went wrong */
#define PONDER_ENV_INVALID_ARGUMENT 2 /* a bad option, action or state */
/* save(): the buffer is too small; set *size to the bytes needed. */
#define PONDER_ENV_BUFFER_TOO_SMALL 3

#define PONDER_ENV_MESSAGE_CAPACITY 512
typedef struct ponder_env_error {
  char message[PONDER_ENV_MESSAGE_CAPACITY];
} ponder_env_error;

/* Writes a printf-style message into `error` (which may be NULL) and
 * returns `code`: `return ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT,
 * "action %d", action);` */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static inline int32_t
ponder_env_fail(ponder_env_error* error, int32_t code, const char* format,
                ...) {
  if (error != NULL) {
    va_list args;
    va_start(args, format);
    vsnprintf(error->message, sizeof(error->message), format, args);
    va_end(args);
  }
  return code;
}

/* What an instance is, as describe() tells it. The pointers point into
 * memory the plugin owns and keeps valid while the instance lives; Ponder
 * copies what they point to at once. */
typedef struct ponder_env_spec {
  int32_t observation_size; /* doubles per observation, >= 1 */
  int32_t num_actions;      /* actions are 0 .. num_actions - 1, >= 1 */
  int32_t time_limit; /* default episode step limit, >= 1 (--time_limit) */
  /* One step's reward always lies in [reward_low, reward_high]; finite. */
  double reward_low;
  double reward_high;
  /* observation_size values each: every observation value i lies in
   * [observation_low[i], observation_high[i]]; -INFINITY or INFINITY for an
   * unbounded side. Ponder refuses an observation outside them, or NaN. */
  const double* observation_low;
  const double* observation_high;
  /* Values reset_to() takes (`ponder rollout --init_state`); 0 if the plugin
   * has no reset_to. */
  int32_t state_size;
  /* Names of the values diagnostics() writes (logged beside observations);
   * 0 and NULL if it has none. */
  int32_t diagnostics_count;
  const char* const* diagnostic_names;
} ponder_env_spec;

/* An instance: whatever the plugin's create() allocates. */
typedef struct ponder_env ponder_env;

typedef struct ponder_env_api {
  uint32_t abi_version; /* PONDER_ENV_ABI_VERSION */
  uint32_t struct_size; /* sizeof(ponder_env_api) */
  const char* name;     /* a short name for messages, e.g. "catch" */

  /* A new instance from the text of --env_options ("" when not given).
   * Returns NULL and writes `error` for options it does not accept. */
  ponder_env* (*create)(const char* options, ponder_env_error* error);
  void (*destroy)(ponder_env* env);
  int32_t (*describe)(const ponder_env* env, ponder_env_spec* spec,
                      ponder_env_error* error);

  /* Starts an episode from a state drawn deterministically from `seed`. */
  int32_t (*reset)(ponder_env* env, uint64_t seed, ponder_env_error* error);
  /* Optional (NULL): starts an episode from the `size` (= state_size)
   * values of `state`. */
  int32_t (*reset_to)(ponder_env* env, const double* state, int32_t size,
                      ponder_env_error* error);
  /* Applies `action` (Ponder has checked its range); writes the reward and
   * whether the task ended (1) or not (0). */
  int32_t (*step)(ponder_env* env, int32_t action, double* reward,
                  int32_t* terminated, ponder_env_error* error);
  /* Writes the current observation: `size` (= observation_size) values. */
  int32_t (*observe)(const ponder_env* env, double* out, int32_t size,
                     ponder_env_error* error);

  /* Writes the complete state into `buffer` and its length into *size. If
   * it needs more than `capacity` bytes, sets *size to what it needs and
   * returns PONDER_ENV_BUFFER_TOO_SMALL (Ponder retries with that much). */
  int32_t (*save)(const ponder_env* env, void* buffer, size_t capacity,
                  size_t* size, ponder_env_error* error);
  /* Puts back a state save() wrote, exactly: every field it holds. */
  int32_t (*restore)(ponder_env* env, const void* bytes, size_t size,
                     ponder_env_error* error);

  /* Optional (NULL): writes `count` (= diagnostics_count) named values. */
  int32_t (*diagnostics)(const ponder_env* env, double* values, int32_t count,
                         ponder_env_error* error);
} ponder_env_api;

#if defined(_WIN32)
#define PONDER_ENV_EXPORT __declspec(dllexport)
#else
#define PONDER_ENV_EXPORT __attribute__((visibility("default")))
#endif

/* The entry point every plugin defines. */
PONDER_ENV_EXPORT const ponder_env_api* ponder_env_plugin(void);

#ifdef __cplusplus
}
#endif

#endif /* PONDER_ENV_PLUGIN_H_ */
