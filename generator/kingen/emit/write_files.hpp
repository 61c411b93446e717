// Writes generated files all-or-nothing: each goes to a temporary of its own beside its target and is renamed into
// place only once every one of them was written, so a failing, interrupted or concurrent run leaves no half-written
// output.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace kingen::emit {

struct OutputFile {
    std::string path;
    std::string content;
};

// Creates missing directories. Each temporary, `.<file>.kingen-<pid>-<random>.tmp` in the target's directory, is
// created exclusively (never through a planted symbolic link), so concurrent runs cannot mix their output; first
// removes the temporaries of that name left by runs that are no longer alive. Throws kingen::Error when anything
// cannot be written.
void write_files(const std::vector<OutputFile>& files);

// Makes SIGINT, SIGTERM and SIGHUP (those not ignored) remove the temporaries write_files has open, then end the
// process as the signal would have. For the command line; call once at start.
void remove_temporaries_on_signals();

}  // namespace kingen::emit
