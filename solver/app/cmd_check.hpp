#pragma once
// `fvpm check SCENE [--set k=v ...]`: validates a scene, builds its initial state and first stage,
// and prints the resolved scene (TOML) followed by '#' lines with its hash and cost estimate.
#include <string>
#include <vector>

int cmd_check(const std::string& path, const std::vector<std::string>& sets);
