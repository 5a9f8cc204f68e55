/**
 * @file vgFuzzInput.h
 * @brief Decoding of a fuzzer's bytes into the values the core's fuzz targets need, and the
 * contract checks they share.
 *
 * Every read is total: past the end of the input it returns the smallest choice, so every byte
 * string is a valid case and a shorter input is a simpler one (what libFuzzer's minimisation
 * wants). Doubles come either from a range or, now and then, from the hostile set (NaN, ±Inf,
 * denormals, the largest finite values, signed zeros).
 */
#ifndef vgFuzzInput_h
#define vgFuzzInput_h

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace vgfuzz
{

class Input
{
public:
  Input(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }

  std::uint8_t Byte()
  {
    return this->Position < this->Size ? this->Data[this->Position++] : 0;
  }

  /// An integer in [lo, hi], from as few bytes as the range needs.
  std::int64_t Int(std::int64_t lo, std::int64_t hi)
  {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo);
    std::uint64_t v = 0;
    for (std::uint64_t s = span; s != 0; s >>= 8)
    {
      v = (v << 8) | this->Byte();
    }
    return lo + static_cast<std::int64_t>(span == ~std::uint64_t(0) ? v : v % (span + 1));
  }

  bool Bool()
  {
    return (this->Byte() & 1) != 0;
  }

  /// A fraction in [0, 1] with 16 bits of resolution.
  double Unit()
  {
    return static_cast<double>(this->Int(0, 65535)) / 65535.0;
  }

  /// A value in [lo, hi], uniform in 16 bits.
  double Range(double lo, double hi)
  {
    return lo + (hi - lo) * this->Unit();
  }

  /// A value whose magnitude spans 10^lo10 … 10^hi10, either sign when `signed`.
  double Magnitude(double lo10, double hi10, bool withSign)
  {
    const double m = std::pow(10.0, this->Range(lo10, hi10));
    return withSign && this->Bool() ? -m : m;
  }

  /// The hostile values a double can hold.
  double Hostile()
  {
    switch (this->Int(0, 9))
    {
      case 0:
        return std::numeric_limits<double>::quiet_NaN();
      case 1:
        return std::numeric_limits<double>::infinity();
      case 2:
        return -std::numeric_limits<double>::infinity();
      case 3:
        return std::numeric_limits<double>::denorm_min();
      case 4:
        return 1e-311;
      case 5:
        return std::numeric_limits<double>::max();
      case 6:
        return -std::numeric_limits<double>::max();
      case 7:
        return -0.0;
      case 8:
        return static_cast<double>(std::numeric_limits<float>::max());
      default:
        return std::numeric_limits<double>::min();
    }
  }

  /// Mostly Range(lo, hi); one time in `oneIn` a hostile value.
  double Maybe(double lo, double hi, int oneIn = 16)
  {
    return this->Int(0, oneIn - 1) == 0 ? this->Hostile() : this->Range(lo, hi);
  }

  std::size_t Remaining() const
  {
    return this->Size - this->Position;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Position = 0;
};

/// A broken contract: prints what and where, then aborts, which libFuzzer reports as a crash
/// with its reproducer.
[[noreturn]] inline void Fail(const char* what, const char* file, int line)
{
  std::fprintf(stderr, "vgfuzz: contract broken at %s:%d: %s\n", file, line, what);
  std::abort();
}

#define VGFUZZ_CHECK(condition)                                                                    \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      ::vgfuzz::Fail(#condition, __FILE__, __LINE__);                                              \
    }                                                                                              \
  } while (0)

/// Every channel finite and in [0, 1], premultiplied colour at most alpha (with float slack).
inline void CheckPremultipliedImage(const float* rgba, std::size_t pixels)
{
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const float* c = rgba + 4 * p;
    for (int k = 0; k < 4; ++k)
    {
      if (!(c[k] >= 0.0f && c[k] <= 1.0f))
      {
        std::fprintf(stderr, "vgfuzz: pixel %zu channel %d is %g\n", p, k, double(c[k]));
        Fail("pixel channel finite and in [0, 1]", __FILE__, __LINE__);
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      if (!(c[k] <= c[3] + 1e-5f))
      {
        std::fprintf(stderr, "vgfuzz: pixel %zu colour %d %g above alpha %g\n", p, k, double(c[k]),
          double(c[3]));
        Fail("premultiplied colour <= alpha", __FILE__, __LINE__);
      }
    }
  }
}

} // namespace vgfuzz

#endif
