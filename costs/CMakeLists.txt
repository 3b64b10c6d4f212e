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

add_library(ponder_costs
  cost_profile.cc
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_profiles.cc
)
target_link_libraries(ponder_costs
  PUBLIC ponder_base ponder_common absl::statusor absl::strings
  PRIVATE ponder_envs absl::status)

# `ponder calibrate`: measures this build's costs with its real search,
# network and training code.
add_library(ponder_calibration calibration.cc)
target_link_libraries(ponder_calibration
  PUBLIC ponder_base ponder_common absl::statusor
  PRIVATE ponder_actor ponder_mcts ponder_learner ponder_net ponder_envs
  absl::status absl::strings absl::str_format)
