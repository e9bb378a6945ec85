// host/base/heap_pages.cpp: the heap is advised for huge pages, and blocks as large as a
// render's pixels come from it.
#include "base/heap_pages.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace rt {
namespace {

#if !defined(__SANITIZE_ADDRESS__)
// The mapping of /proc/self/smaps that holds an address: its header line (the name last,
// "[heap]" for the heap) and its VmFlags line ("hg": advised for huge pages).
struct Mapping {
    std::string header, flags;
};

Mapping mappingAt(const void* address) {
    const auto at = reinterpret_cast<std::uintptr_t>(address);
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    Mapping mapping;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t low = 0, high = 0;
        char dash = 0;
        std::istringstream range(line);
        if (range >> std::hex >> low >> dash >> high && dash == '-') {
            inside = at >= low && at < high;
            if (inside) mapping.header = line;
        } else if (inside && line.starts_with("VmFlags:")) {
            mapping.flags = line + " ";
            return mapping;
        }
    }
    return mapping;
}
#endif

TEST(HeapPages, AdvisesTheHeapAndKeepsARendersPixelsOnIt) {
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer's allocator owns every block: there is no glibc heap to advise.
    EXPECT_FALSE(preferHugeHeapPages());
#else
    const std::string enabled = hugePagesSetting();
    if (!hugePagesForAdvice(enabled)) {
        // A kernel that gives advised memory no huge pages ("never", or none at all): the heap
        // is left as it was. The machine these tests were written on says
        // "always [madvise] never".
        EXPECT_FALSE(preferHugeHeapPages()) << enabled;
        return;
    }
    ASSERT_TRUE(preferHugeHeapPages());
    EXPECT_TRUE(preferHugeHeapPages());  // once: asked again, the same answer
    // 640 x 480 pixels of 16 bytes, the default scene's, and a block near the limit: both
    // above glibc's default mmap threshold (128 KiB), so they would have had mappings of their
    // own; both end inside the advised heap ("hg").
    for (const std::size_t bytes : {std::size_t(640 * 480 * 16), heapPagesBlockLimit / 2}) {
        char* block = static_cast<char*>(std::malloc(bytes));
        ASSERT_NE(block, nullptr);
        const Mapping mapping = mappingAt(block + bytes - 1);
        std::free(block);
        EXPECT_NE(mapping.flags.find(" hg "), std::string::npos) << bytes << ": " << mapping.flags;
    }
    // More than the pad at once: the heap grows for each block under the limit (no huge
    // pages there), as glibc's dynamic threshold would have it, rather than mapping each apart.
    constexpr std::size_t large = heapPagesBlockLimit - (std::size_t(1) << 20);
    std::array<char*, heapPagesPad / large + 2> blocks{};
    for (char*& block : blocks) block = static_cast<char*>(std::malloc(large));
    for (char* block : blocks) {
        ASSERT_NE(block, nullptr);
        const Mapping mapping = mappingAt(block);
        EXPECT_TRUE(mapping.header.ends_with("[heap]")) << mapping.header;
    }
    for (char* block : blocks) std::free(block);
#endif
}

// A user's own malloc tunables stand: the advice is not taken where GLIBC_TUNABLES names one.
TEST(HeapPages, LeavesTheHeapToAUsersMallocTunables) {
    EXPECT_TRUE(tunesMalloc("glibc.malloc.hugetlb=0"));
    EXPECT_TRUE(tunesMalloc("glibc.pthread.rseq=0:glibc.malloc.mmap_threshold=131072"));
    EXPECT_FALSE(tunesMalloc("glibc.pthread.rseq=0"));
    EXPECT_FALSE(tunesMalloc("glibc.cpu.x86_shstk=on:xglibc.malloc.hugetlb=1"));
    EXPECT_FALSE(tunesMalloc(""));
}

// The kernel's setting, as /sys/kernel/mm/transparent_hugepage/enabled shows it: the chosen
// mode in brackets.
TEST(HeapPages, AsksOnlyWhereTheKernelGivesHugePagesForAdvice) {
    EXPECT_TRUE(hugePagesForAdvice("always [madvise] never"));
    EXPECT_TRUE(hugePagesForAdvice("[always] madvise never"));
    EXPECT_FALSE(hugePagesForAdvice("always madvise [never]"));
    EXPECT_FALSE(hugePagesForAdvice(""));  // no such file: a kernel without them
}

}  // namespace
}  // namespace rt
