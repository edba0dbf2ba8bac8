#pragma once
/// The memory a request may use: large requests are refused before allocating, with an estimate.

#include <cstddef>
#include <string>

namespace mrtt {

/// Half the physical memory (8 GiB when it cannot be determined): what a limit of 0 stands for.
std::size_t default_memory_limit();

/// `limit`, or default_memory_limit() when it is 0.
std::size_t memory_limit_or_default(std::size_t limit);

/// "1.5 GiB", "12 MiB", "640 B": for messages.
std::string format_bytes(std::size_t bytes);

/// Refuses a request before it allocates: throws LimitExceeded (Limit::memory_bytes) reading
/// "<request> <needs> <bytes>, above the limit of <limit>" when the estimate `bytes` is above
/// `limit` (0: the default). Every memory refusal of the library goes through here. A NaN or
/// infinite estimate is above every limit.
void check_memory_limit(double bytes, std::size_t limit, const std::string& request, const std::string& needs = "needs");

/// Parses "4G", "512M", "64k", "1.5GiB" or a plain byte count (binary units); throws
/// InvalidInput naming `where` otherwise.
std::size_t parse_bytes(const std::string& text, const std::string& where);

}  // namespace mrtt
