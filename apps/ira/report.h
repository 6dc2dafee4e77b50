#pragma once
// How subcommands report a failure: "ira <command>: <message naming file, line or field>".

#include <string>

#include "ira/core/error.h"

namespace ira::cli {

// Prints the error and returns the exit code that goes with it (130 for cancellation, else 1).
int reportError(const std::string& command, const Error& error);

}  // namespace ira::cli
