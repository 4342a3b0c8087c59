#pragma once
// Where the test programs find robodyn's models/ folder.
//
// The path lives in one translation unit (models_dir.cc) instead of a -D on every test's
// command line: a path on the command line differs between clones and worktrees, so every
// test object would miss the shared compiler cache; here only models_dir.cc does.
#include <string>

namespace robodyn::test_support {
const std::string& models_dir();
}  // namespace robodyn::test_support

#define ROBODYN_MODELS_DIR (::robodyn::test_support::models_dir())
