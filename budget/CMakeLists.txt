# The kind alone, for settings/experiment_config.h (which holds it) without
# the meters.
add_library(ponder_budget_kind budget_kind.cc)
target_link_libraries(ponder_budget_kind
  PUBLIC ponder_base absl::statusor absl::strings
  PRIVATE ponder_proto absl::status)

# The built-in cost profiles become string constants, so the binary carries
# them; editing a profile re-runs this step.
file(GLOB PONDER_PROFILE_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/profiles/*.json)
list(SORT PONDER_PROFILE_FILES)
set(PONDER_BUILTIN_PROFILE_ENTRIES "")
foreach(profile_file ${PONDER_PROFILE_FILES})
  get_filename_component(profile_name ${profile_file} NAME_WE)
  file(READ ${profile_file} profile_text)
  string(APPEND PONDER_BUILTIN_PROFILE_ENTRIES
         "      {\"${profile_name}\", R\"ponder_profile(${profile_text})ponder_profile\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${profile_file})
endforeach()
configure_file(builtin_profiles.cc.in
               ${CMAKE_CURRENT_BINARY_DIR}/builtin_profiles.cc @ONLY)

# The global budget (one meter per kind), the time ledger, operation counts
# and the modeled clock's cost profiles.
add_library(ponder_budget
  budget_meter.cc
  cost_profile.cc
  deadline.cc
  time_ledger.cc
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_profiles.cc
)
# cost_profile.cc checks a profile's environment sections against envs/.
target_link_libraries(ponder_budget
  PUBLIC ponder_base ponder_budget_kind ponder_common absl::statusor
  absl::strings
  PRIVATE ponder_envs absl::status)
