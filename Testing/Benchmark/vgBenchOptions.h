/**
 * @file vgBenchOptions.h
 * @brief The command line of vgBench, parsed once in main and read by the runner and the report.
 */
#ifndef vgBenchOptions_h
#define vgBenchOptions_h

#include <string>

namespace vgbench
{
struct Options
{
  bool Quick = false, Smoke = false, GPU = true, Fixed = true;
  /// --ceiling: measure and print this machine's ceiling (vgCeiling.h) only.
  bool CeilingOnly = false;
  int Frames = 7, Size = 512;
  /// The threads the mappers use (all the machine has): the per-thread rates divide by it.
  int Threads = 1;
  /// --reference-cache DIR: reuse reference images saved there by an earlier run (keyed by
  /// scene name, projection, reconstruction and size; for iterating on one technique, stale if
  /// a scene or the reference integrator changes) and save the ones computed.
  std::string ReferenceCache;
  /// --projection ortho|persp: run only that projection (both by default).
  std::string Projection;
  /// --paired: after each scene, time every fixed-point configuration (and every GPU one under
  /// PairedLimitMs) again against the configurations of ours at equal or lower error, in
  /// PairedRounds alternating rounds (ours, VTK, ours, VTK, ...), so that both see the machine
  /// in the same state; the sweep itself times all of ours first and VTK's mappers minutes later.
  /// Ours are the fastest such configuration in the sweep and up to PairedCandidates - 1 others
  /// within PairedSlack of its sweep time (the sweep's order is as noisy as its times: a
  /// configuration with 10 % fewer samples and the same error can time 20 % slower there); each
  /// is timed in every round, and the one with the lowest median ratio is reported.
  bool Paired = false;
  int PairedRounds = 3;
  int PairedCandidates = 3;
  double PairedSlack = 0.25;
  double PairedLimitMs = 500;
  std::string Out = "out/bench", Only, Skip, Report,
              Ch2 = "/usr/share/mricron/templates/ch2.nii.gz",
              AAL = "/usr/share/mricron/templates/aal.nii.gz";
};
} // namespace vgbench

#endif
