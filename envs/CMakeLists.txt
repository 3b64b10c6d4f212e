add_library(ponder_envs
  acrobot.cc
  cartpole.cc
  env_check.cc
  mountaincar.cc
  options.cc
  plugin_environment.cc
  plugin_library.cc
  racecar.cc
  racecar_reference.cc
  racecar_world.cc
  registry.cc
)
# racecar_world.h includes Bullet's headers, so Bullet is PUBLIC.
target_link_libraries(ponder_envs PUBLIC
  ponder_base ponder_common absl::status absl::statusor absl::span
  absl::strings PkgConfig::BULLET
  PRIVATE absl::str_format ${CMAKE_DL_LIBS})
# GCC fuses a*b+c into FMA instructions when the target has them
# (-march=native), which changes the last bits; gym parity needs plain
# multiply-then-add.
target_compile_options(ponder_envs PRIVATE -ffp-contract=off)
