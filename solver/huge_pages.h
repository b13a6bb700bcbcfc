#pragma once
// Large N² buffers (the dense exchange matrix, its estimate triangle) are
// first touched one 4 KiB page at a time otherwise: a fault per page, which
// on a virtual machine costs more than writing the page. Transparent huge
// pages cut that 512-fold; with the kernel in `madvise` mode they must be
// asked for, before the first touch.
#include <cstddef>

namespace vfs {

// Asks for huge pages over the 2 MiB-aligned part of [p, p + bytes). A hint:
// does nothing where the kernel has no transparent huge pages or refuses.
void advise_huge_pages(void* p, size_t bytes);

}  // namespace vfs
