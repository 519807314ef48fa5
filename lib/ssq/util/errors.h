#pragma once
// The exception taxonomy of the suite. Each class maps to one documented exit
// status, so a Makefile can tell a bad input from a solver failure.
#include <stdexcept>
#include <string>

namespace ssq {

enum ExitStatus : int {
  kExitOk = 0,
  kExitFailure = 1,   // numerical failure, stage not available, gave up
  kExitUsage = 2,     // bad command line
  kExitDataError = 65,  // input data malformed or inconsistent (EX_DATAERR)
  kExitInternal = 70,   // a bug: unexpected exception (EX_SOFTWARE)
  kExitIoError = 74,    // cannot read or write a file (EX_IOERR)
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  virtual int exit_status() const = 0;
};

// Malformed, truncated or inconsistent input (bad mesh, wrong schema, fingerprint mismatch).
class InputError : public Error {
 public:
  using Error::Error;
  int exit_status() const override { return kExitDataError; }
};

// A file could not be opened, read, written or renamed.
class IoError : public Error {
 public:
  using Error::Error;
  int exit_status() const override { return kExitIoError; }
};

// A solver did not converge or a factorization was singular.
class NumericalError : public Error {
 public:
  using Error::Error;
  int exit_status() const override { return kExitFailure; }
};

// Options that are individually valid but make no sense together.
class UsageError : public Error {
 public:
  using Error::Error;
  int exit_status() const override { return kExitUsage; }
};

}  // namespace ssq
