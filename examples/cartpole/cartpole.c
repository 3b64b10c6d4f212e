/* gym's CartPole as a Ponder environment plugin, bit for bit the built-in
 * `--env=cartpole` (envs/cartpole.cc): the same float64 formulas in the same
 * order, and the same reset draws (std::mt19937_64 seeded with the seed, 53
 * bits per uniform, envs/seeding.h), so that Ponder can measure what calling
 * an environment through the plugin ABI costs (bench/env_bench.cc) and test
 * that a plugin changes nothing (tests/envs/plugin_environment_test.cc).
 *
 * State and observation: x, x_dot, theta, theta_dot. Actions: 0 pushes left,
 * 1 right. Reward +1 per step; terminated when |x| > 2.4 or |theta| > 12
 * degrees; 200 steps (CartPole-v0) unless --time_limit says otherwise. No
 * options.
 *
 * Bit-identity needs the compiler to keep a*b+c as a multiply and an add:
 * build with -ffp-contract=off (examples/CMakeLists.txt does).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ponder_env_plugin.h"

#define kPi 3.14159265358979323846
/* Derived as gym derives them, so that every rounding matches. */
static const double kGravity = 9.8;
static const double kMassCart = 1.0;
static const double kMassPole = 0.1;
static const double kLength = 0.5; /* half the pole's length */
static const double kForceMag = 10.0;
static const double kTau = 0.02;
static const double kXThreshold = 2.4;
#define kThetaThreshold (12 * 2 * kPi / 360)

struct ponder_env {
  double state[4];
};

static const double kLow[4] = {-2 * 2.4, -INFINITY, -2 * kThetaThreshold,
                               -INFINITY};
static const double kHigh[4] = {2 * 2.4, INFINITY, 2 * kThetaThreshold,
                                INFINITY};

/* MT19937-64 (Matsumoto and Nishimura), as std::mt19937_64. */
enum { kMtSize = 312, kMtMiddle = 156 };
typedef struct {
  uint64_t words[kMtSize];
  int next;
} mt19937_64;

static void mt_seed(mt19937_64* mt, uint64_t seed) {
  mt->words[0] = seed;
  for (int i = 1; i < kMtSize; ++i) {
    const uint64_t previous = mt->words[i - 1];
    mt->words[i] =
        6364136223846793005ull * (previous ^ (previous >> 62)) + (uint64_t)i;
  }
  mt->next = kMtSize;
}

static uint64_t mt_next(mt19937_64* mt) {
  static const uint64_t kMatrix[2] = {0, 0xB5026F5AA96619E9ull};
  const uint64_t upper = 0xFFFFFFFF80000000ull, lower = 0x7FFFFFFFull;
  if (mt->next >= kMtSize) {
    for (int i = 0; i < kMtSize; ++i) {
      const uint64_t x =
          (mt->words[i] & upper) | (mt->words[(i + 1) % kMtSize] & lower);
      mt->words[i] =
          mt->words[(i + kMtMiddle) % kMtSize] ^ (x >> 1) ^ kMatrix[x & 1];
    }
    mt->next = 0;
  }
  uint64_t y = mt->words[mt->next++];
  y ^= (y >> 29) & 0x5555555555555555ull;
  y ^= (y << 17) & 0x71D67FFFEDA60000ull;
  y ^= (y << 37) & 0xFFF7EEE000000000ull;
  y ^= y >> 43;
  return y;
}

static double uniform(mt19937_64* mt, double low, double high) {
  return low + (high - low) * ((double)(mt_next(mt) >> 11) * 0x1.0p-53);
}

static ponder_env* cartpole_create(const char* options,
                                   ponder_env_error* error) {
  if (options[0] != '\0') {
    ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT,
                    "cartpole takes no options (got '%s')", options);
    return NULL;
  }
  struct ponder_env* env = calloc(1, sizeof(struct ponder_env));
  if (env == NULL) ponder_env_fail(error, PONDER_ENV_ERROR, "out of memory");
  return env;
}

static void cartpole_destroy(ponder_env* env) { free(env); }

static int32_t cartpole_describe(const ponder_env* env, ponder_env_spec* spec,
                                 ponder_env_error* error) {
  spec->observation_size = 4;
  spec->num_actions = 2;
  spec->time_limit = 200;
  spec->reward_low = 1.0;
  spec->reward_high = 1.0;
  spec->observation_low = kLow;
  spec->observation_high = kHigh;
  spec->state_size = 4;
  spec->diagnostics_count = 0;
  spec->diagnostic_names = NULL;
  return PONDER_ENV_OK;
}

static int32_t cartpole_reset(ponder_env* env, uint64_t seed,
                              ponder_env_error* error) {
  mt19937_64 mt;
  mt_seed(&mt, seed);
  for (int i = 0; i < 4; ++i) env->state[i] = uniform(&mt, -0.05, 0.05);
  return PONDER_ENV_OK;
}

static int32_t cartpole_reset_to(ponder_env* env, const double* state,
                                 int32_t size, ponder_env_error* error) {
  memcpy(env->state, state, sizeof(env->state));
  return PONDER_ENV_OK;
}

/* gym 0.26's CartPoleEnv.step with the Euler integrator; keep the grouping
 * of every expression. */
static int32_t cartpole_step(ponder_env* env, int32_t action, double* reward,
                             int32_t* terminated, ponder_env_error* error) {
  const double total_mass = kMassPole + kMassCart;
  const double pole_mass_length = kMassPole * kLength;
  double* s = env->state;
  const double force = action == 1 ? kForceMag : -kForceMag;
  const double costheta = cos(s[2]);
  const double sintheta = sin(s[2]);
  const double temp =
      (force + pole_mass_length * (s[3] * s[3]) * sintheta) / total_mass;
  const double thetaacc =
      (kGravity * sintheta - costheta * temp) /
      (kLength * (4.0 / 3.0 - kMassPole * (costheta * costheta) / total_mass));
  const double xacc =
      temp - pole_mass_length * thetaacc * costheta / total_mass;
  s[0] = s[0] + kTau * s[1];
  s[1] = s[1] + kTau * xacc;
  s[2] = s[2] + kTau * s[3];
  s[3] = s[3] + kTau * thetaacc;
  *reward = 1.0;
  *terminated = s[0] < -kXThreshold || s[0] > kXThreshold ||
                s[2] < -kThetaThreshold || s[2] > kThetaThreshold;
  return PONDER_ENV_OK;
}

static int32_t cartpole_observe(const ponder_env* env, double* out,
                                int32_t size, ponder_env_error* error) {
  memcpy(out, env->state, sizeof(env->state));
  return PONDER_ENV_OK;
}

static int32_t cartpole_save(const ponder_env* env, void* buffer,
                             size_t capacity, size_t* size,
                             ponder_env_error* error) {
  *size = sizeof(env->state);
  if (capacity < sizeof(env->state)) return PONDER_ENV_BUFFER_TOO_SMALL;
  memcpy(buffer, env->state, sizeof(env->state));
  return PONDER_ENV_OK;
}

static int32_t cartpole_restore(ponder_env* env, const void* bytes, size_t size,
                                ponder_env_error* error) {
  if (size != sizeof(env->state)) {
    return ponder_env_fail(error, PONDER_ENV_INVALID_ARGUMENT,
                           "a state is %zu bytes, not %zu", sizeof(env->state),
                           size);
  }
  memcpy(env->state, bytes, sizeof(env->state));
  return PONDER_ENV_OK;
}

static const ponder_env_api kCartPoleApi = {PONDER_ENV_ABI_VERSION,
                                            sizeof(ponder_env_api),
                                            "cartpole",
                                            cartpole_create,
                                            cartpole_destroy,
                                            cartpole_describe,
                                            cartpole_reset,
                                            cartpole_reset_to,
                                            cartpole_step,
                                            cartpole_observe,
                                            cartpole_save,
                                            cartpole_restore,
                                            NULL};

PONDER_ENV_EXPORT const ponder_env_api* ponder_env_plugin(void) {
  return &kCartPoleApi;
}
