#pragma once
// Helpers shared by the bridge tests.

#include <string>

#include "bridge/load.hpp"

namespace bi::test {

// examples/<name> in the source tree.
std::string examplePath(const std::string& name);
bridge::LoadedBridge loadExample(const std::string& name);
// The example file's text, for tests that parse a variant of it.
std::string readExampleText(const std::string& name);

// Text of a small valid model description, for tests that tweak one field.
std::string smallModelText();

}  // namespace bi::test
