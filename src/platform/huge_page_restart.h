// huge_page_restart.h: lets a short-lived command back its big allocations with transparent huge pages.
// A headless render of a 1M-triangle model touches ~200 MB of fresh memory (the file, tinygltf's copy,
// MeshData, Mesa's buffers, llvmpipe's framebuffer), and on virtual machines like the reference one each
// 4 KiB first-touch page fault costs microseconds: 0.3-0.5 s of a 1.3 s render. glibc (2.35+) madvises its
// large blocks for huge pages only when GLIBC_TUNABLES holds glibc.malloc.hugetlb=1 at process start, so
// the command re-executes itself once with it added (measured here: 1.35 s -> 0.9 s for 1M triangles,
// 0.33 s -> 0.24 s for the bundled model). Where THP is off or glibc is older the setting does nothing.
#pragma once

#include <string>
#include <vector>

namespace qv {

// Re-executes /proc/self/exe with the same arguments and glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES,
// but only when this process was started as `<exe> <command_args...>` (so a test that calls a command
// in-process is never replaced) and GLIBC_TUNABLES does not already choose a hugetlb setting (which also
// stops a second restart). Returns when it did not re-execute; the caller then simply carries on.
void restart_with_huge_pages(const std::vector<std::string>& command_args);

}  // namespace qv
