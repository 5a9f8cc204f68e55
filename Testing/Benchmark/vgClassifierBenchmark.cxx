// vgClassifierBenchmark — voxels per second of vtkVGClassifier (not a test).
//
//   vgClassifierBenchmark [ch2.nii.gz] [--size N] [--runs R]
//
// Classifies the MRI head ch2 (181 x 217 x 181, unsigned char) and a synthetic N^3 float
// volume (vtkVGMarschnerLobbSource, default 512^3) on 1 and 2 threads, to unsigned char and to
// float RGBA, and prints the median wall time of R (default 5) executions after one warm-up,
// as voxels per second, with the process CPU time (all threads; user and system) of that run. Each
// execution is a full filter update (Modified() + Update()); the first one builds the
// transfer-function table and allocates the output, the later ones reuse both (the first run's
// time is printed too). Paths: the STDThread vtkSMPTools backend; exact integer
// tables classify through a per-value lookup of the output bytes, other tables through
// Coordinate + Classify; no -march=native, so the same code runs on any x86-64.
#include "vtkVGClassifier.h"
#include "vtkVGMarschnerLobbSource.h"

#include "vgTestScenes.h" // CurvedRampProperty

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <sys/resource.h>
#include <thread>
#include <vector>

namespace
{

double Seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The process's CPU time so far (all threads), user and system (page faults land there).
struct CpuTimes
{
  double User = 0;
  double System = 0;
};
CpuTimes Cpu()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return CpuTimes{ usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec,
    usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec };
}

void Benchmark(const char* name, vtkImageData* image, int runs)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  double range[2];
  scalars->GetFiniteRange(range, 0);
  int dims[3];
  image->GetDimensions(dims);
  const double voxels = static_cast<double>(image->GetNumberOfPoints());
  auto property = vgtest::CurvedRampProperty(range[0], range[1], true);
  std::printf("\n%s: %d x %d x %d %s voxels (%.1f M), range [%g, %g]\n", name, dims[0], dims[1],
    dims[2], scalars->GetDataTypeAsString(), voxels / 1e6, range[0], range[1]);
  for (int outputType : { VTK_UNSIGNED_CHAR, VTK_FLOAT })
  {
    for (int threads : { 1, 2 })
    {
      vtkNew<vtkVGClassifier> classifier;
      classifier->SetInputData(image);
      classifier->SetVolumeProperty(property);
      classifier->SetOutputScalarType(outputType);
      classifier->SetNumberOfThreads(threads);
      auto t0 = std::chrono::steady_clock::now();
      classifier->Update(); // warm-up: builds the table, touches the memory
      const double first = Seconds(t0);
      const void* buffer = classifier->GetOutput()->GetPointData()->GetScalars()->GetVoidPointer(0);
      bool reused = true;
      std::vector<double> times;
      std::vector<CpuTimes> cpu;
      for (int r = 0; r < runs; ++r)
      {
        classifier->Modified();
        const CpuTimes c0 = Cpu();
        t0 = std::chrono::steady_clock::now();
        classifier->Update();
        times.push_back(Seconds(t0));
        const CpuTimes c1 = Cpu();
        cpu.push_back(CpuTimes{ c1.User - c0.User, c1.System - c0.System });
        reused = reused &&
          classifier->GetOutput()->GetPointData()->GetScalars()->GetVoidPointer(0) == buffer;
      }
      // The median run, and the CPU time it took.
      std::vector<std::size_t> order(times.size());
      for (std::size_t r = 0; r < order.size(); ++r)
      {
        order[r] = r;
      }
      std::sort(order.begin(), order.end(),
        [&](std::size_t a, std::size_t b) { return times[a] < times[b]; });
      const std::size_t medianRun = order[order.size() / 2];
      const double median = times[medianRun];
      std::printf("  %-13s out, %d thread%s: median %7.3f s (min %.3f, max %.3f; CPU user %.3f s, "
                  "system %.3f s) = %7.1f Mvoxel/s  [first run %.3f s%s; table %lld entries, %s, "
                  "max error %.2g]\n",
        outputType == VTK_FLOAT ? "float" : "unsigned char", threads, threads > 1 ? "s" : " ",
        median, times[order.front()], times[order.back()], cpu[medianRun].User,
        cpu[medianRun].System, voxels / median / 1e6, first,
        reused ? ", output buffer reused after it" : ", output reallocated every run",
        static_cast<long long>(classifier->GetNumberOfTableEntries()),
        classifier->GetTableExactPerValue() ? "exact per value (lookup path)"
                                            : "adaptive (interpolating path)",
        classifier->GetMaximumTableError());
    }
  }
}
} // namespace

int main(int argc, char* argv[])
{
  std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  int size = 512;
  int runs = 5;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      size = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
    {
      runs = std::max(1, std::atoi(argv[++i]));
    }
    else
    {
      ch2 = argv[i];
    }
  }
  std::printf("vgClassifierBenchmark: vtkSMPTools backend STDThread (set per execution), "
              "median of %d runs after a warm-up; %u hardware threads\n",
    runs, std::thread::hardware_concurrency());
  // Wall times on a shared machine depend on what else runs: say how loaded it was.
  if (std::FILE* load = std::fopen("/proc/loadavg", "r"))
  {
    char line[128] = { 0 };
    if (std::fgets(line, sizeof(line), load))
    {
      std::printf("load average at start: %s", line);
    }
    std::fclose(load);
  }

  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(ch2.c_str());
  reader->Update();
  if (reader->GetErrorCode() || !reader->GetOutput()->GetPointData()->GetScalars())
  {
    std::fprintf(stderr, "cannot read %s\n", ch2.c_str());
    return EXIT_FAILURE;
  }
  Benchmark("ch2", reader->GetOutput(), runs);

  vtkNew<vtkVGMarschnerLobbSource> source;
  source->SetDimensions(size, size, size);
  // The source runs its loop through vtkSMPTools: threads for generating it too.
  vtkSMPTools::LocalScope(
    vtkSMPTools::Config{ 0, "STDThread", false }, [&]() { source->Update(); });
  Benchmark("Marschner-Lobb", source->GetOutput(), runs);
  return EXIT_SUCCESS;
}
