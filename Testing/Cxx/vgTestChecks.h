/**
 * @file vgTestChecks.h
 * @brief The C++ tests' check recorder, so that every test reports its checks the same way.
 */
#ifndef vgTestChecks_h
#define vgTestChecks_h

#include <cstdlib>
#include <iostream>
#include <string>

namespace vgtest
{

/**
 * Each check prints "ok: <what>" or "FAILED: <what>"; Finish prints "passed" or "FAILED" and
 * gives the test's exit status, a failure if any check failed.
 */
class Checks
{
public:
  bool operator()(bool ok, const std::string& what)
  {
    std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
    this->Count += ok ? 0 : 1;
    return ok;
  }
  int Failures() const
  {
    return this->Count;
  }
  int Finish() const
  {
    std::cout << (this->Count ? "FAILED" : "passed") << "\n";
    return this->Count ? EXIT_FAILURE : EXIT_SUCCESS;
  }

private:
  int Count = 0;
};

} // namespace vgtest

#endif
