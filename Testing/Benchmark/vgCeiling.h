/**
 * @file vgCeiling.h
 * @brief This machine's ceiling for the work one ray-casting sample does: how many samples a
 * second one core reaches with the best possible loop, scalar and at each vector width the CPU
 * has (Google Highway, runtime dispatch), from cache and from memory, for a trilinear sample
 * alone, with a transfer-table lookup and compositing, and with a gradient and shading on top.
 * The benchmark divides the ray caster's measured samples/s by it, so a speed reads as "this
 * much of what the machine can do", not only as a ratio to VTK's mappers.
 *
 * What "best possible" means here: rays of one tile in lockstep (parallel, all inside the
 * volume's interior, so no lane ever leaves, terminates or needs a bounds test), 8-bit voxels,
 * the step 0.5 voxel, float arithmetic. It is an upper bound for a renderer, which also pays for
 * ray setup, skipping, termination and the edges of the volume.
 */
#ifndef vgCeiling_h
#define vgCeiling_h

#include <string>
#include <vector>

namespace vgceiling
{
/// What one sample does.
enum class Work
{
  Trilinear, ///< 8 corners, 7 lerps (MIP's work)
  Table,     ///< + the transfer-table lookup (two RGBA entries, lerped) and front-to-back over
  Shaded,    ///< + the gradient by central differences (24 more voxels), normalised, diffuse light
};

/// Where the voxels come from.
enum class Source
{
  Cache, ///< a 32³ volume (32 KiB: in L1/L2 the whole run)
  Memory ///< a 320³ volume (31 MiB: beyond the caches; 128³ in a brief run)
};

struct Result
{
  std::string Path; ///< "C++" (plain C++, one ray at a time) or the Highway target's name
  int Lanes = 1;    ///< rays per vector
  Work What = Work::Trilinear;
  Source From = Source::Cache;
  int Size = 0;                ///< the volume's points per axis
  double SamplesPerSecond = 0; ///< on one thread
  double Checksum = 0;         ///< the sum of every ray's result in one run (equal across paths)
};

const char* Name(Work work);
const char* Name(Source source);

/// Every path × work × source, each timed for about `seconds` on the calling thread; `brief`
/// (the smoke test) takes a 128³ volume with fewer rays for "memory".
std::vector<Result> Measure(double seconds, bool brief = false);

/// The largest relative difference between a path's checksum and the plain C++ one of the same
/// work and source: every path does the same arithmetic up to float rounding and fused
/// multiply-adds, so anything beyond ~1e-4 is a wrong loop, not a fast one.
double WorstChecksumDifference(const std::vector<Result>& results);

/// The fastest path's samples/s for `work` from `source` (0 when not measured).
double Best(const std::vector<Result>& results, Work work, Source source);
} // namespace vgceiling

#endif
