#include "vgBenchResults.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace vgbench
{
namespace
{
std::vector<std::string> SplitFields(const std::string& text)
{
  std::vector<std::string> fields;
  std::stringstream stream(text);
  std::string field;
  while (std::getline(stream, field, ','))
  {
    fields.push_back(field);
  }
  return fields;
}

/// A row of results.csv (at least the 23 fields every version wrote; later columns optional).
Row ParseRow(const std::vector<std::string>& f)
{
  Row r;
  r.Scene = f[0];
  r.Projection = f[1];
  r.Technique = f[2];
  r.Config = f[3];
  r.SampleVoxels = std::atof(f[4].c_str());
  r.ERT = std::atof(f[5].c_str());
  r.Opacity = f[6];
  r.Classification = f[7];
  r.Interpolation = f[8];
  r.SpaceLeaping = f[9] == "1";
  r.MedianMs = std::atof(f[10].c_str());
  r.MinMs = std::atof(f[11].c_str());
  r.Frames = std::atoi(f[12].c_str());
  r.RMSE = std::atof(f[13].c_str());
  r.PSNR = std::atof(f[14].c_str());
  r.MaxAbs = std::atof(f[15].c_str());
  r.Over1 = std::atof(f[16].c_str());
  r.Over4 = std::atof(f[17].c_str());
  r.SSIM = std::atof(f[18].c_str());
  r.IsoMismatch = std::atof(f[19].c_str());
  r.IsoDepthRMS = std::atof(f[20].c_str());
  r.PeakMB = std::atof(f[21].c_str());
  r.Samples = std::atoll(f[22].c_str());
  r.Skipped = f.size() > 23 ? std::atoll(f[23].c_str()) : 0;
  if (f.size() > 26)
  {
    r.FloatRMSE = std::atof(f[24].c_str());
    r.FloatPSNR = std::atof(f[25].c_str());
    r.FloatMaxAbs = std::atof(f[26].c_str());
  }
  if (f.size() > 28)
  {
    r.WindowDigest = f[27];
    r.FloatDigest = f[28];
  }
  if (f.size() > 29)
  {
    r.CeilingWork = f[29];
  }
  // The nearest sweep of a trilinear scene is labelled so (CasterConfigs) and measured against
  // the nearest reference.
  r.SceneReference = r.Config.find(" nearest") == std::string::npos;
  return r;
}
} // namespace

void Results::AddSceneKey(const std::string& scene, const std::string& projection)
{
  const SceneKey key(scene, projection);
  if (std::find(this->SceneKeys.begin(), this->SceneKeys.end(), key) == this->SceneKeys.end())
  {
    this->SceneKeys.push_back(key);
  }
}

bool Results::MeetsHeadline(const Row& r)
{
  return r.RMSE <= 1.0 / 255 && r.MaxAbs <= 4.0 / 255;
}

bool Results::AsAccurate(const Row& r, const Row& v)
{
  return r.Scene == v.Scene && r.Projection == v.Projection && r.Technique.rfind("vtkVG", 0) == 0 &&
    r.SceneReference && r.RMSE <= v.RMSE && r.MaxAbs <= v.MaxAbs;
}

const Row* Results::OursAsAccurate(const Row& v) const
{
  const Row* best = nullptr;
  for (const Row& r : this->Rows)
  {
    if (AsAccurate(r, v) && (!best || r.MedianMs < best->MedianMs))
    {
      best = &r;
    }
  }
  return best;
}

const Row* Results::Fastest(const std::string& scene, const std::string& projection,
  const std::string& technique, bool headline) const
{
  const Row* best = nullptr;
  for (const Row& r : this->Rows)
  {
    if (r.Scene != scene || r.Projection != projection || r.Technique != technique ||
      !r.SceneReference || (headline && !MeetsHeadline(r)))
    {
      continue;
    }
    if (!best || (headline ? r.MedianMs < best->MedianMs : r.RMSE < best->RMSE))
    {
      best = &r;
    }
  }
  return best;
}

const Row* Results::Find(
  const SceneKey& key, const std::string& technique, const std::string& config) const
{
  for (const Row& r : this->Rows)
  {
    if (r.Scene == key.first && r.Projection == key.second && r.Technique == technique &&
      r.Config == config)
    {
      return &r;
    }
  }
  return nullptr;
}

void Results::WriteCSV(const std::string& dir) const
{
  std::ofstream csv(dir + "results.csv");
  // Round-trip precision: --report re-reads these numbers, and the headline's thresholds
  // (e.g. a maximum error of exactly 4/255) must compare the same as in the run.
  csv.precision(17);
  csv << "scene,projection,technique,config,sample_distance_voxels,early_termination,"
         "opacity_model,classification,interpolation,space_leaping,median_ms,min_ms,frames,"
         "rmse,psnr_db,max_abs,frac_over_1,frac_over_4,ssim,iso_mask_mismatch,"
         "iso_depth_rms_voxels,peak_mb,samples,skipped_splats,float_rmse,float_psnr_db,"
         "float_max_abs,window_digest,float_digest,ceiling_work\n";
  for (const Row& r : this->Rows)
  {
    csv << r.Scene << "," << r.Projection << "," << r.Technique << "," << r.Config << ","
        << r.SampleVoxels << "," << r.ERT << "," << r.Opacity << "," << r.Classification << ","
        << r.Interpolation << "," << (r.SpaceLeaping ? 1 : 0) << "," << r.MedianMs << "," << r.MinMs
        << "," << r.Frames << "," << r.RMSE << "," << r.PSNR << "," << r.MaxAbs << "," << r.Over1
        << "," << r.Over4 << "," << r.SSIM << "," << r.IsoMismatch << "," << r.IsoDepthRMS << ","
        << r.PeakMB << "," << r.Samples << "," << r.Skipped << "," << r.FloatRMSE << ","
        << r.FloatPSNR << "," << r.FloatMaxAbs << "," << r.WindowDigest << "," << r.FloatDigest
        << "," << r.CeilingWork << "\n";
  }
  std::ofstream floors(dir + "floors.csv");
  floors.precision(17);
  floors << "scene,projection,floor_psnr_db\n";
  for (const auto& f : this->Floors)
  {
    floors << f.first.first << "," << f.first.second << "," << f.second << "\n";
  }
  std::ofstream conv(dir + "convergence.csv");
  conv << "scene,opacity_model,sample_distance_voxels,rmse,max_abs,order\n";
  for (const ConvergenceRow& c : this->ConvergenceRows)
  {
    conv << this->ConvergenceScene << "," << c.Model << "," << c.SampleVoxels << "," << c.RMSE
         << "," << c.MaxAbs << "," << c.Order << "\n";
  }
  WriteCeilingCSV(this->Ceiling, dir + "ceiling.csv");
}

void WriteCeilingCSV(const std::vector<vgceiling::Result>& ceiling, const std::string& path)
{
  std::ofstream csv(path);
  csv.precision(17);
  csv << "path,lanes,work,source,size,samples_per_second,checksum\n";
  for (const vgceiling::Result& c : ceiling)
  {
    csv << c.Path << "," << c.Lanes << "," << static_cast<int>(c.What) << ","
        << static_cast<int>(c.From) << "," << c.Size << "," << c.SamplesPerSecond << ","
        << c.Checksum << "\n";
  }
}

double Results::CeilingFor(const Row& r) const
{
  for (const vgceiling::Work work :
    { vgceiling::Work::Trilinear, vgceiling::Work::Table, vgceiling::Work::Shaded })
  {
    if (r.CeilingWork == vgceiling::Name(work))
    {
      return vgceiling::Best(this->Ceiling, work, vgceiling::Source::Memory);
    }
  }
  return 0;
}

void Results::WritePairedCSV(const std::string& dir) const
{
  if (this->Paired.empty())
  {
    return;
  }
  std::ofstream csv(dir + "paired.csv");
  csv.precision(17);
  csv << "scene,projection,vtk_technique,vtk_config,ours_technique,ours_config,rounds,"
         "ours_ms,vtk_ms,ratio,ratio_min,ratio_max,candidates\n";
  for (const PairedRow& p : this->Paired)
  {
    const Row& v = this->Rows[p.VTK];
    const Row& o = this->Rows[p.Ours];
    csv << v.Scene << "," << v.Projection << "," << v.Technique << "," << v.Config << ","
        << o.Technique << "," << o.Config << "," << p.Rounds << "," << p.OursMs << "," << p.VTKMs
        << "," << p.Ratio << "," << p.RatioLo << "," << p.RatioHi << "," << p.Candidates << "\n";
  }
}

bool Results::Load(const std::string& dir)
{
  std::ifstream csv(dir + "/results.csv");
  std::string line;
  if (!std::getline(csv, line))
  {
    return false;
  }
  while (std::getline(csv, line))
  {
    const std::vector<std::string> f = SplitFields(line);
    if (f.size() < 23)
    {
      continue;
    }
    this->Rows.push_back(ParseRow(f));
    this->AddSceneKey(this->Rows.back().Scene, this->Rows.back().Projection);
  }
  std::ifstream floors(dir + "/floors.csv");
  std::getline(floors, line);
  while (std::getline(floors, line))
  {
    const std::vector<std::string> f = SplitFields(line);
    if (f.size() >= 3)
    {
      this->Floors[{ f[0], f[1] }] = std::atof(f[2].c_str());
    }
  }
  std::ifstream ceiling(dir + "/ceiling.csv");
  std::getline(ceiling, line);
  while (std::getline(ceiling, line))
  {
    const std::vector<std::string> f = SplitFields(line);
    if (f.size() >= 7)
    {
      vgceiling::Result c;
      c.Path = f[0];
      c.Lanes = std::atoi(f[1].c_str());
      c.What = static_cast<vgceiling::Work>(std::atoi(f[2].c_str()));
      c.From = static_cast<vgceiling::Source>(std::atoi(f[3].c_str()));
      c.Size = std::atoi(f[4].c_str());
      c.SamplesPerSecond = std::atof(f[5].c_str());
      c.Checksum = std::atof(f[6].c_str());
      this->Ceiling.push_back(c);
    }
  }
  std::ifstream conv(dir + "/convergence.csv");
  std::getline(conv, line);
  while (std::getline(conv, line))
  {
    const std::vector<std::string> f = SplitFields(line);
    if (f.size() >= 6)
    {
      this->ConvergenceScene = f[0];
      this->ConvergenceRows.push_back({ f[1], std::atof(f[2].c_str()), std::atof(f[3].c_str()),
        std::atof(f[4].c_str()), f[5] == "nan" || f[5] == "-nan" ? NAN : std::atof(f[5].c_str()) });
    }
  }
  return true;
}
} // namespace vgbench
