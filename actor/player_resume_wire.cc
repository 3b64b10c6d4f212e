#include "actor/player_resume_wire.h"

#include "transport/convert.h"

namespace ponder {

void ToProto(const PlayerResumePoint& point, proto::PlayerResume* out) {
  out->set_next_episode(point.next_episode);
  out->set_total_real_steps(point.total_real_steps);
  ToProto(point.counts, out->mutable_counts());
  out->set_nu(point.normalization.nu);
  out->set_eta(point.normalization.eta);
  out->set_sigma(point.normalization.sigma);
  out->mutable_planning_state()->Assign(point.planning_state.begin(),
                                        point.planning_state.end());
}

PlayerResumePoint FromProto(const proto::PlayerResume& resume) {
  return {.next_episode = resume.next_episode(),
          .total_real_steps = resume.total_real_steps(),
          .counts = FromProto(resume.counts()),
          .normalization = {.nu = resume.nu(),
                            .eta = resume.eta(),
                            .sigma = resume.sigma()},
          .planning_state = {resume.planning_state().begin(),
                             resume.planning_state().end()}};
}

}  // namespace ponder
