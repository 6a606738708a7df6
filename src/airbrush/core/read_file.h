// read_file_bytes: the one way airbrush reads an input file whole.
#pragma once

#include <cstddef>
#include <string>

#include "airbrush/core/limits.h"

namespace airbrush {

/// The bytes of the regular file at `path`. Refuses, with an Error naming the path, anything that is not a
/// regular file (a folder, a FIFO, a device such as /dev/zero: nothing blocks or reads forever), an empty
/// file, and a file over `max_bytes` (checked before reading and again while reading, should it grow).
/// `what` names what the file should be, for the messages ("a mesh file").
std::string read_file_bytes(const std::string& path, const char* what,
                            std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace airbrush
