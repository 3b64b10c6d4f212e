// A status line for long-running commands: on a terminal one line rewritten
// in place, otherwise plain lines at most every few seconds (so logs stay
// short), with messages printed in between.
//
//   StatusLine status(stdout, /*rewrite=*/isatty(1), /*plain_every_s=*/5);
//   status.Show("12/60 s ...", /*force=*/false);
//   status.Say("learner exited");  // its own line, keeps the status intact
//   status.Close();                // before the caller prints anything else
#ifndef PONDER_EXPERIMENT_STATUS_LINE_H_
#define PONDER_EXPERIMENT_STATUS_LINE_H_

#include <cstdio>
#include <string>

namespace ponder {

class StatusLine {
 public:
  // `out` may be nullptr: then nothing is shown.
  StatusLine(FILE* out, bool rewrite, double plain_every_s)
      : out_(out), rewrite_(rewrite), plain_every_s_(plain_every_s) {}

  // Shows `line`; when not rewriting, only if plain_every_s has passed since
  // the last plain line or `force` is set.
  void Show(const std::string& line, bool force);
  // Prints `message` on its own line.
  void Say(const std::string& message);
  // Ends a rewritten line.
  void Close();

 private:
  FILE* out_;
  bool rewrite_;
  double plain_every_s_;
  bool line_open_ = false;
  double last_plain_ = -1e18;
};

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_STATUS_LINE_H_
