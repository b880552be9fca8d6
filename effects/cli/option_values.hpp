#pragma once
// The values of command-line options, each read whole or refused with a UsageError that
// names the option and quotes what was given: shared by every subcommand's parser.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace plume::cli {

// "text" in double quotes, as error messages show what the user typed.
std::string quoted(std::string_view text);

// " (did you mean "x"?)" when `word` looks like a misspelt candidate, else "".
std::string suggestion(std::string_view word, std::span<const std::string_view> candidates);

// The whole of `text` as an unsigned integer.
std::optional<std::uint64_t> to_unsigned(std::string_view text);

std::uint64_t unsigned_value(std::string_view option, std::string_view text);  // 0 or more
std::uint64_t positive_value(std::string_view option, std::string_view text);  // 1 or more
// A positive finite number (from_chars also reads "inf" and "nan": neither is accepted).
double positive_number(std::string_view option, std::string_view text);
// 0 (all cores) to kMaxThreads.
int threads_value(std::string_view option, std::string_view text);
// A non-empty file name.
std::string file_value(std::string_view option, std::string_view text);

}  // namespace plume::cli
