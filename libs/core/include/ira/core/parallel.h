#pragma once
// Data parallelism over TBB. Bodies run concurrently and must not share unsynchronised state.

#include <cstddef>
#include <functional>

namespace ira {

// Calls body(i) for every i in [begin, end), in parallel. `grain` is the smallest chunk handed to
// one task (1 = let TBB choose). Exceptions thrown by a body propagate to the caller.
void parallelFor(std::size_t begin, std::size_t end, const std::function<void(std::size_t)>& body,
                 std::size_t grain = 1);

// Calls body(chunkBegin, chunkEnd) over disjoint chunks that cover [begin, end), in parallel;
// cheaper than parallelFor when per-index work is tiny.
void parallelForRange(std::size_t begin, std::size_t end,
                      const std::function<void(std::size_t, std::size_t)>& body,
                      std::size_t grain = 1024);

// Number of worker threads TBB will use (the machine's cores unless limited).
int workerCount();

// Limits the worker threads for the rest of the process (0 = no limit). Used by `--threads`.
void setWorkerLimit(int threads);

}  // namespace ira
