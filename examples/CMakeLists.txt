# Environment plugins written against include/ponder_env_plugin.h, built as
# an author outside the tree would build them (C99, that one header, nothing
# else of Ponder): build/examples/catch.so and cartpole.so.
#
# ponder_plugin(TARGET OUTPUT source... [DEFINES d...]): a loadable module
# named OUTPUT.so.
function(ponder_plugin target output)
  cmake_parse_arguments(ARG "" "" "DEFINES" ${ARGN})
  add_library(${target} MODULE ${ARG_UNPARSED_ARGUMENTS})
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME ${output} C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/include)
  # -ffp-contract=off: the cartpole plugin matches the built-in bit for bit
  # only without fused multiply-adds (as envs/ is compiled).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter
    -pedantic -ffp-contract=off)
  target_compile_definitions(${target} PRIVATE ${ARG_DEFINES})
  target_link_libraries(${target} PRIVATE m)
endfunction()

# bsuite's Catch (docs/environments.md).
ponder_plugin(catch_plugin catch catch/catch.c)
# The built-in CartPole as a plugin, for the plugin ABI's cost and
# exactness (bench/env_bench.cc, tests/envs/).
ponder_plugin(cartpole_plugin cartpole cartpole/cartpole.c)
