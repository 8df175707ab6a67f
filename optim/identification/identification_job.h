#pragma once
// An identification job (`adrc identify`, docs/identification.md): the settings as the user
// gives them (the parameter list, method, loss and input hold in their command-line forms),
// checked before any file is read and resolved into the IdentificationOptions of Identify()
// (identifier.h). Messages name the command-line option: "--window = 0: must be a number > 0".
//
// Checked in this order (the first bad field is reported): --params, --method, --loss,
// --window, --max-gap, --max-relative-std, --segment, --coulomb-velocity (finite and > 0),
// --order (1 … 4), --stride (≥ 0), --threads (≥ 0), --input-hold (zoh or linear).

#include <string>

#include "optim/identification/identification_options.h"

namespace adrc {

struct IdentificationJob {
  std::string params = "default";         ///< names and groups, comma-separated
  std::string method = "equation-error";  ///< or "output-error"
  std::string loss = "none";              ///< none, huber:K, cauchy:K
  double window = 0.1;                    ///< Savitzky–Golay window [s]
  int order = 2;                          ///< Savitzky–Golay degree, 1 … 4
  int stride = 0;                         ///< samples between equations (0: the window)
  std::string input_hold = "zoh";         ///< or "linear"
  bool skip_bad_rows = false;             ///< of the log reader
  double max_gap = 5.0;                   ///< of the log reader: a gap is this × the median step
  double max_relative_std = 0.5;          ///< identifiability threshold (units of the scale)
  double segment = 0.25;                  ///< output error: segment length [s]
  double coulomb_velocity = 0.01;         ///< v_ε of tanh(v / v_ε) [rad/s]
  int threads = 0;                        ///< 0 = all cores
  bool strict = false;                    ///< unidentifiable requested parameters are an error

  /// Empty when the job can run, otherwise the message naming the first bad field.
  std::string Validate() const;
};

/// The options of Identify() for a job; threads 0 become the number of cores. Throws InputError
/// with the message of job.Validate() when it fails.
IdentificationOptions ResolveIdentificationOptions(const IdentificationJob& job);

}  // namespace adrc
