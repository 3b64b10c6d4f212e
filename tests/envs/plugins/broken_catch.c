/* examples/catch/catch.c with one fault chosen at compile time, for
 * `ponder check-env`'s tests (tests/envs/env_check_test.cc), each a mistake a
 * plugin's author makes:
 *   -DBROKEN_RESTORE  restore forgets the paddle's column;
 *   -DBROKEN_OBSERVE  the paddle is observed as 2, outside its bounds [0, 1];
 *   -DBROKEN_RESET    reset draws the ball's column from a counter, not only
 *                     from the seed.
 * The original's table is renamed and copied with the faulty entry.
 */
#define ponder_env_plugin catch_original_api
#include "catch/catch.c"
#undef ponder_env_plugin

#if defined(BROKEN_RESTORE)
static int32_t broken_restore(ponder_env* env, const void* bytes, size_t size,
                              ponder_env_error* error) {
  const int32_t paddle = env->paddle_column;
  const int32_t code = catch_restore(env, bytes, size, error);
  env->paddle_column = paddle;
  return code;
}
#elif defined(BROKEN_OBSERVE)
static int32_t broken_observe(const ponder_env* env, double* out, int32_t size,
                              ponder_env_error* error) {
  const int32_t code = catch_observe(env, out, size, error);
  out[(env->rows - 1) * env->columns + env->paddle_column] = 2.0;
  return code;
}
#elif defined(BROKEN_RESET)
static int32_t broken_reset(ponder_env* env, uint64_t seed,
                            ponder_env_error* error) {
  static uint64_t resets = 0;
  return catch_reset(env, seed + resets++, error);
}
#endif

static ponder_env_api broken_api;

PONDER_ENV_EXPORT const ponder_env_api* ponder_env_plugin(void) {
  broken_api = *catch_original_api();
#if defined(BROKEN_RESTORE)
  broken_api.restore = broken_restore;
#elif defined(BROKEN_OBSERVE)
  broken_api.observe = broken_observe;
#elif defined(BROKEN_RESET)
  broken_api.reset = broken_reset;
#endif
  return &broken_api;
}
