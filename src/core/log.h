// The logger: the one piece of global state. Warnings go to stderr unless quiet.
#pragma once
#include <fmt/format.h>

#include <string>

namespace haze {

void setLogQuiet(bool quiet);
bool logQuiet();
void logWarning(const std::string& msg);
void logInfo(const std::string& msg);

}  // namespace haze
