/* What first touching fresh memory costs on this machine (docs/performance.md,
   "Current main after session 6"): maps N MiB, asks for huge pages (or not),
   writes one byte per 4 KiB, three times in one process, on OMP_NUM_THREADS
   threads. Not part of the CMake build:
     gcc -O2 -fopenmp bench/first_touch.c -o /tmp/first_touch
     OMP_NUM_THREADS=1 /tmp/first_touch 1 737     # huge pages, 737 MiB
     OMP_NUM_THREADS=1 /tmp/first_touch 0 737     # 4 KiB pages */
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <time.h>

static double wall(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double cpu(void) {
  struct rusage r;
  getrusage(RUSAGE_SELF, &r);
  return r.ru_utime.tv_sec + r.ru_stime.tv_sec + 1e-6 * (r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: first_touch HUGE(0|1) MIB\n");
    return 2;
  }
  const int huge = atoi(argv[1]);
  const size_t n = (size_t)atoi(argv[2]) << 20, align = (size_t)2 << 20;
  for (int round = 0; round < 3; ++round) {
    char* p = mmap(0, n + align, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return 1;
    char* a = (char*)(((size_t)p + align - 1) & ~(align - 1));
    if (huge) madvise(a, n, MADV_HUGEPAGE);
    const double w = wall(), c = cpu();
#pragma omp parallel for
    for (size_t i = 0; i < n; i += 4096) a[i] = 1;
    printf("round %d, huge pages %d: %.3f s wall, %.3f s cpu\n", round + 1, huge, wall() - w, cpu() - c);
    if (round < 2) munmap(p, n + align);  /* the next round may get these pages back */
  }
  return 0;
}
