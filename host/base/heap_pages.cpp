#include "base/heap_pages.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#define RT_HEAP_PAGES 1
#endif

namespace rt {

#if RT_HEAP_PAGES
namespace {

bool adviseHeap() {
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && tunesMalloc(tunables)) return false;
    // Where the kernel gives no huge pages for advice, the pad would buy nothing.
    if (!hugePagesForAdvice(hugePagesSetting())) return false;
    // A block larger than what the top of the heap has left (keepcost) grows the heap by
    // itself and the pad.
    const std::size_t grow = mallinfo2().keepcost + (std::size_t(64) << 10);
    if (grow >= heapPagesBlockLimit) return false;
    // A fixed mmap threshold (glibc stops adjusting it once M_TOP_PAD is set) at glibc's most,
    // so that blocks up to 32 MiB (a render's pixels) come from the advised heap, as its
    // dynamic threshold would let them after their first free. Trimming keeps the pad.
    if (mallopt(M_MMAP_THRESHOLD, int(heapPagesBlockLimit)) == 0 ||
        mallopt(M_TOP_PAD, int(heapPagesPad)) == 0)
        return false;
    const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
    void* volatile block = std::malloc(grow);
    std::free(block);
    const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
    constexpr std::uintptr_t hugePage = std::uintptr_t(2) << 20;
    const std::uintptr_t start = (before + hugePage - 1) & ~(hugePage - 1);
    if (after <= start) return false;
    return madvise(reinterpret_cast<void*>(start), after - start, MADV_HUGEPAGE) == 0;
}

}  // namespace
#endif

bool tunesMalloc(std::string_view glibcTunables) {
    // name=value pairs separated by colons; only whole names count
    for (std::size_t start = 0; start <= glibcTunables.size();) {
        const std::size_t end = std::min(glibcTunables.find(':', start), glibcTunables.size());
        if (glibcTunables.substr(start, end - start).starts_with("glibc.malloc.")) return true;
        start = end + 1;
    }
    return false;
}

std::string hugePagesSetting() {
    std::string enabled;
    std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), enabled);
    return enabled;
}

bool hugePagesForAdvice(std::string_view enabled) {
    return enabled.find("[always]") != std::string_view::npos ||
           enabled.find("[madvise]") != std::string_view::npos;
}

bool preferHugeHeapPages() {
#if RT_HEAP_PAGES
    static const bool advised = adviseHeap();  // once; thread-safe
    return advised;
#else
    return false;
#endif
}

}  // namespace rt
