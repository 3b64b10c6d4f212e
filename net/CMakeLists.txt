add_library(ponder_net
  checkpoint.cc
  dense.cc
  gradients.cc
  layout.cc
  network.cc
  parameters.cc
  trainer.cc
)
# layout.h and activation.h include Eigen, so Eigen is PUBLIC.
target_link_libraries(ponder_net
  PUBLIC ponder_base ponder_common Eigen3::Eigen absl::status absl::statusor
  absl::span
  PRIVATE absl::strings)
# GCC 12 warns inside its own AVX-512 intrinsics as Eigen uses them
# (_mm512_undefined_ps); the warning is about the header, not this code.
target_compile_options(ponder_net PRIVATE -Wno-maybe-uninitialized)
