// Where a test process writes its files: one folder of its own, <temp>/stripcheck-test-<pid>,
// removed when the process exits with every test passed (a failure keeps it for a look;
// STRIPCHECK_KEEP_SCRATCH=1 keeps it always). Until 2026-12-22 the tests' folders stayed
// behind: 8 GB in /tmp after a few hundred runs of the suite. Nothing else is removed: the
// folder's name carries this process's id and only the tests write under it.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace stripcheck::testing
{
  inline std::filesystem::path scratch_root()
  {
    return std::filesystem::temp_directory_path() / ("stripcheck-test-" + std::to_string(::getpid()));
  }

  /// Removes scratch_root() at exit (static destruction, after the tests ran) when they passed.
  struct ScratchRemover
  {
    // GoogleTest's UnitTest is a function-local static: made here first, it is destroyed
    // after this object, so the destructor below may still ask it.
    ScratchRemover() { ::testing::UnitTest::GetInstance(); }
    ~ScratchRemover()
    {
      const char *keep = std::getenv("STRIPCHECK_KEEP_SCRATCH");
      if ((keep != nullptr && *keep != '\0' && std::string(keep) != "0") || !::testing::UnitTest::GetInstance()->Passed())
        return;
      std::error_code ignored; // a folder that cannot be removed is left, as before
      std::filesystem::remove_all(scratch_root(), ignored);
    }
  };
  inline ScratchRemover scratch_remover;

  /// A path in this test process's own scratch folder (parent created).
  inline std::filesystem::path scratch(const std::string &name)
  {
    const std::filesystem::path d = scratch_root() / name;
    std::filesystem::create_directories(d.parent_path());
    return d;
  }
} // namespace stripcheck::testing
