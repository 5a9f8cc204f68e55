#include "vgCompositing.h"
#include "vgCoreTestNumbers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <random>
#include <vector>

namespace
{

using vg::RGBA;

using vgcoretest::Inf;
using vgcoretest::NaN;

// Random valid premultiplied samples: A in [0, maxAlpha], each colour channel in [0, A].
std::vector<RGBA> RandomSamples(std::mt19937& generator, std::size_t n, float maxAlpha)
{
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<RGBA> samples(n);
  for (RGBA& sample : samples)
  {
    sample.A = maxAlpha * unit(generator);
    sample.R = sample.A * unit(generator);
    sample.G = sample.A * unit(generator);
    sample.B = sample.A * unit(generator);
  }
  return samples;
}

float MaxChannelDifference(const RGBA& a, const RGBA& b)
{
  return std::fmax(std::fmax(std::fabs(a.R - b.R), std::fabs(a.G - b.G)),
    std::fmax(std::fabs(a.B - b.B), std::fabs(a.A - b.A)));
}

long double ReferenceOpacity(double opacityPerUnitLength, double stepOverUnitDistance)
{
  if (opacityPerUnitLength == 1.0)
  {
    return 1.0L;
  }
  return -std::expm1l(std::log1pl(-static_cast<long double>(opacityPerUnitLength)) *
    static_cast<long double>(stepOverUnitDistance));
}

const double UnitOpacities[] = { 1e-12, 1e-6, 0.5, 1.0 - 1e-12, 1.0 };
const double Steps[] = { 1e-6, 1.0, 8.0 };

/// Every channel of c is exactly want's (an RGBA, or the double accumulator).
template <typename Colour>
void ExpectRGBA(const Colour& c, const Colour& want)
{
  EXPECT_EQ(c.R, want.R);
  EXPECT_EQ(c.G, want.G);
  EXPECT_EQ(c.B, want.B);
  EXPECT_EQ(c.A, want.A);
}

TEST(Compositing, SingleOperatorsUsePremultipliedOver)
{
  // Guards against non-premultiplied formulas (an extra factor of src.A) or swapped operands.
  // Dyadic values: every product and sum below is exact in float.
  RGBA frontToBack{ 0.25f, 0.125f, 0.0f, 0.5f };
  CompositeFrontToBack(frontToBack, RGBA{ 0.5f, 0.25f, 0.75f, 0.75f });
  ExpectRGBA(frontToBack, RGBA{ 0.5f, 0.25f, 0.375f, 0.875f });

  RGBA backToFront{ 0.5f, 0.25f, 0.75f, 0.75f };
  CompositeBackToFront(backToFront, RGBA{ 0.25f, 0.125f, 0.0f, 0.5f });
  ExpectRGBA(backToFront, RGBA{ 0.5f, 0.25f, 0.375f, 0.875f });
}

TEST(Compositing, AccumulatorIsCompositeFrontToBackBitForBit)
{
  // Guards the vectorised accumulator of the ray caster's direct loop: it must be the scalar
  // operator, per channel, to the last bit (the direct loop and the general path give the same
  // pixels), also from a pixel that already holds something and down to denormal-sized samples.
  std::mt19937 generator(7);
  for (float maxAlpha : { 1.0f, 0.05f, 1e-30f })
  {
    const std::vector<RGBA> samples = RandomSamples(generator, 4000, maxAlpha);
    vg::AccumulatedRGBA scalar{ 0.125, 0.0625, 0.03125, 0.25 };
    vg::FrontToBackAccumulator vector(scalar);
    for (const RGBA& sample : samples)
    {
      vg::CompositeFrontToBack(scalar, sample);
      vector.Under(sample);
      ASSERT_EQ(vector.Alpha(), scalar.A);
    }
    const vg::AccumulatedRGBA got = vector.Get();
    ExpectRGBA(got, scalar);
  }
}

TEST(Compositing, SequencesStartAtTheRightEnd)
{
  // Guards against a back-to-front loop that starts at samples[0] (the nearest) or skips an end.
  const RGBA samples[] = { { 0.5f, 0.0f, 0.0f, 0.5f }, { 0.0f, 1.0f, 0.0f, 1.0f } };
  const RGBA backToFront = vg::CompositeSequenceBackToFront(samples, 2);
  EXPECT_EQ(backToFront.R, 0.5f);
  EXPECT_EQ(backToFront.G, 0.5f);
  EXPECT_EQ(backToFront.A, 1.0f);
  std::size_t used = 99;
  const RGBA frontToBack = vg::CompositeSequenceFrontToBack(samples, 2, 1.0, &used);
  EXPECT_EQ(used, 2u);
  EXPECT_EQ(frontToBack.R, 0.5f);
  EXPECT_EQ(frontToBack.G, 0.5f);
  EXPECT_EQ(frontToBack.A, 1.0f);

  const RGBA none = vg::CompositeSequenceFrontToBack(samples, 0, 0.5, &used);
  EXPECT_EQ(used, 0u);
  EXPECT_EQ(none.A, 0.0f);
  EXPECT_EQ(vg::CompositeSequenceBackToFront(samples, 0).A, 0.0f);
}

TEST(Compositing, BothOrdersAgree)
{
  // Guards against the two orders drifting apart (they are the same associative operator).
  std::mt19937 generator(20240611u);
  for (int trial = 0; trial < 200; ++trial)
  {
    const std::size_t n = 1 + trial % 97;
    const std::vector<RGBA> samples = RandomSamples(generator, n, trial % 2 ? 0.15f : 0.6f);
    std::size_t used = 0;
    const RGBA frontToBack = vg::CompositeSequenceFrontToBack(samples.data(), n, 1.0, &used);
    const RGBA backToFront = vg::CompositeSequenceBackToFront(samples.data(), n);
    EXPECT_EQ(used, n);
    EXPECT_LE(MaxChannelDifference(frontToBack, backToFront), 1e-6f) << "trial " << trial;
  }
}

TEST(Compositing, EarlyTerminationErrorIsBounded)
{
  // Guards against terminating too late (wasted samples) or too early (error above 1 - threshold).
  std::mt19937 generator(7u);
  for (double threshold : { 0.5, 0.9, 0.95, 0.99 })
  {
    for (int trial = 0; trial < 100; ++trial)
    {
      const std::size_t n = 200;
      const std::vector<RGBA> samples = RandomSamples(generator, n, 0.2f);
      std::size_t used = 0;
      const RGBA terminated = vg::CompositeSequenceFrontToBack(samples.data(), n, threshold, &used);
      const RGBA full = vg::CompositeSequenceFrontToBack(samples.data(), n, 1.0, nullptr);
      ASSERT_GE(used, 1u);
      ASSERT_LT(used, n);
      // Stopped as soon as the threshold was reached, not one sample later.
      EXPECT_GE(terminated.A, threshold);
      const RGBA before = vg::CompositeSequenceFrontToBack(samples.data(), used - 1, 1.0, nullptr);
      EXPECT_LT(before.A, threshold);
      // The omitted tail is weighted by 1 - A <= 1 - threshold; 1e-6 allows float rounding.
      const float bound = static_cast<float>(1.0 - threshold) + 1e-6f;
      EXPECT_LE(full.R - terminated.R, bound);
      EXPECT_LE(full.G - terminated.G, bound);
      EXPECT_LE(full.B - terminated.B, bound);
      EXPECT_LE(full.A - terminated.A, bound);
      EXPECT_GE(MaxChannelDifference(full, terminated), 0.0f);
    }
  }
}

TEST(Compositing, ThresholdOneUsesAllSamples)
{
  // Guards against a threshold of 1 (the documented "off") still stopping when A rounds to 1.
  std::mt19937 generator(3u);
  const std::size_t n = 500;
  const std::vector<RGBA> samples = RandomSamples(generator, n, 0.9f);
  for (double threshold : { 1.0, 1.5, Inf, NaN })
  {
    std::size_t used = 0;
    vg::CompositeSequenceFrontToBack(samples.data(), n, threshold, &used);
    EXPECT_EQ(used, n) << threshold;
  }
}

TEST(Compositing, OpaqueSampleStopsAtOnce)
{
  // Guards against continuing past an alpha = 1 sample, and against it not hiding what lies behind.
  const RGBA samples[] = { { 0.25f, 0.5f, 0.75f, 1.0f }, { 1.0f, 1.0f, 1.0f, 1.0f },
    { 0.5f, 0.5f, 0.5f, 0.5f } };
  std::size_t used = 0;
  const RGBA stopped = vg::CompositeSequenceFrontToBack(samples, 3, 0.99, &used);
  EXPECT_EQ(used, 1u);
  ExpectRGBA(stopped, RGBA{ 0.25f, 0.5f, 0.75f, 1.0f });
  const RGBA all = vg::CompositeSequenceFrontToBack(samples, 3, 1.0, &used);
  EXPECT_EQ(used, 3u);
  EXPECT_EQ(MaxChannelDifference(all, stopped), 0.0f);
  EXPECT_EQ(MaxChannelDifference(vg::CompositeSequenceBackToFront(samples, 3), stopped), 0.0f);
}

TEST(Compositing, OpacityExactMatchesLongDoubleReference)
{
  // Guards against 1 - pow(1 - a, s), which loses all precision for tiny a or tiny steps.
  for (double a : UnitOpacities)
  {
    for (double step : Steps)
    {
      const long double reference = ReferenceOpacity(a, step);
      const double opacity = vg::OpacityExact(a, step);
      EXPECT_LE(std::fabs((opacity - reference) / reference), 1e-12L)
        << "a = " << a << " step = " << step;
    }
  }
}

TEST(Compositing, OpacityExactIsStepSizeIndependent)
{
  // Guards against an opacity correction whose image changes with the sample distance: N exact
  // steps of ds / N must composite to one step of ds.
  for (double a : UnitOpacities)
  {
    for (double step : Steps)
    {
      for (int n : { 2, 7, 1000 })
      {
        const double subStep = vg::OpacityExact(a, step / n);
        double accumulated = 0.0;
        for (int k = 0; k < n; ++k)
        {
          accumulated += (1.0 - accumulated) * subStep;
        }
        const double single = vg::OpacityExact(a, step);
        EXPECT_LE(std::fabs(accumulated - single), 1e-12 * single)
          << "a = " << a << " step = " << step << " n = " << n;
      }
    }
  }
}

TEST(Compositing, OpacityTaylorErrorWithinItsBound)
{
  // Guards against the first-order model exceeding its documented error (mu ds)^2 / 2, or
  // underestimating the exact opacity.
  for (double a : { 1e-12, 1e-6, 1e-3, 0.1, 0.5, 0.9, 1.0 - 1e-12, 1.0 })
  {
    for (double step : { 1e-6, 1e-3, 0.1, 0.5, 1.0, 2.0, 8.0 })
    {
      const double taylor = vg::OpacityTaylor(a, step);
      const double exact = vg::OpacityExact(a, step);
      const double opticalDepth = vg::ExtinctionFromUnitOpacity(a) * step;
      const double rounding = 4.0 * std::numeric_limits<double>::epsilon() * exact;
      EXPECT_LE(taylor, 1.0);
      EXPECT_GE(taylor - exact, -rounding) << "a = " << a << " step = " << step;
      EXPECT_LE(taylor - exact, 0.5 * opticalDepth * opticalDepth + rounding)
        << "a = " << a << " step = " << step;
    }
  }
  // Small optical depth: Taylor is x itself.
  EXPECT_DOUBLE_EQ(vg::OpacityTaylor(0.5, 1e-3), std::log(2.0) * 1e-3);
}

TEST(Compositing, OpacityInputConventions)
{
  // Guards against NaN or out-of-range transfer-function values poisoning a whole ray.
  EXPECT_EQ(vg::OpacityExact(NaN, 1.0), 0.0);
  EXPECT_EQ(vg::OpacityTaylor(NaN, 1.0), 0.0);
  EXPECT_EQ(vg::ExtinctionFromUnitOpacity(NaN), 0.0);
  EXPECT_EQ(vg::OpacityExact(0.5, NaN), 0.0);
  EXPECT_EQ(vg::OpacityExact(-0.5, 1.0), 0.0);
  EXPECT_EQ(vg::OpacityExact(1.5, 1.0), 1.0);
  EXPECT_EQ(vg::OpacityTaylor(1.5, 1.0), 1.0);
  EXPECT_EQ(vg::OpacityExact(0.0, 8.0), 0.0);
  EXPECT_EQ(vg::OpacityExact(1.0, 1e-6), 1.0);
  EXPECT_EQ(vg::OpacityTaylor(1.0, 1e-6), 1.0);
  EXPECT_EQ(vg::OpacityExact(1.0, 0.0), 0.0); // no step, no opacity (not NaN from inf * 0)
  EXPECT_EQ(vg::OpacityTaylor(1.0, 0.0), 0.0);
  EXPECT_EQ(vg::OpacityExact(0.5, Inf), 1.0);
  EXPECT_EQ(vg::OpacityExact(0.5, 1.0), 0.5);
  EXPECT_EQ(vg::ExtinctionFromUnitOpacity(0.0), 0.0);
  EXPECT_EQ(vg::ExtinctionFromUnitOpacity(1.0), Inf);
  EXPECT_EQ(vg::ExtinctionFromUnitOpacity(1e-300), 1e-300);
  EXPECT_DOUBLE_EQ(vg::ExtinctionFromUnitOpacity(0.75), std::log(4.0));
}

} // namespace
