#pragma once

#include <string>
#include <vector>

// `gpipm bag export FILE --topic T --format csv|jsonl [-o OUT] [options]`; `args` are the words after
// `export`. Returns the exit code: 0 done, 1 error (message on stderr), 2 usage error.
int run_export_command(const std::vector<std::string>& args);

