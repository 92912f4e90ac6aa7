#pragma once
// What each option's value must look like, by option name, for every command at once
// (--dt means the same in simulate and basin): checked by Arguments when a command line is
// parsed, before any work, whether or not the command goes on to read the value.

#include <string>

namespace spinscape::app {

/// Throws InputError "--NAME: ..." when value does not fit the option's grammar: numbers
/// (positive, >= 0, whole, counts), WxH sizes, NAME=VALUE, NAME=LO:HI, choices, or any
/// non-empty text.
void checkOptionValue(const std::string& name, const std::string& value);

}  // namespace spinscape::app
