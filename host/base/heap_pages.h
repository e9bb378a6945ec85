// Transparent huge pages for the heap. Creating a pipeline on lavapipe allocates some 10 MB of
// small blocks (Mesa's NIR passes) and each 4 KiB page pays a fault on first touch: over a
// quarter of the default scene's pipeline phase here (docs/performance.md, section 5).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rt {

// Grows the heap by heapPagesPad at once and asks the kernel for huge pages there
// (madvise(MADV_HUGEPAGE)), keeping blocks under heapPagesBlockLimit on the heap, as glibc's
// own glibc.malloc.hugetlb=1 tunable would if it could be set from inside the process. Once per
// process; returns whether the advice was taken (false without glibc, under AddressSanitizer,
// where the kernel gives no huge pages for advice, or where GLIBC_TUNABLES sets malloc's own
// tunables: the user's choice stands, glibc.malloc.hugetlb=0 included; in these cases malloc's
// settings are left as they were).
bool preferHugeHeapPages();

// The kernel's /sys/kernel/mm/transparent_hugepage/enabled line ("always [madvise] never"),
// or "" where it has none.
std::string hugePagesSetting();

// Whether that line gives huge pages to advised memory.
bool hugePagesForAdvice(std::string_view enabled);

// Whether a GLIBC_TUNABLES value sets any of malloc's tunables (glibc.malloc.*).
bool tunesMalloc(std::string_view glibcTunables);

inline constexpr std::size_t heapPagesPad = std::size_t(64) << 20;
inline constexpr std::size_t heapPagesBlockLimit = std::size_t(32) << 20;  // glibc's most

}  // namespace rt
