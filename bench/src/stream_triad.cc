// a[i] = b[i] + s c[i] over arrays of n doubles, repeated: the memory
// bandwidth one process gets (STREAM's triad, McCalpin). bench/stream_triad
// runs it alone and as two processes at once, for the ceiling that memory
// bandwidth puts on the 2-rank speed-up of a streaming kernel.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char **argv)
{
  if (argc != 3)
    {
      std::fprintf(stderr, "usage: stream_triad N REPEATS\n");
      return 1;
    }
  const std::size_t   n = std::strtoull(argv[1], nullptr, 10);
  const int           repeats = std::atoi(argv[2]);
  std::vector<double> a(n, 1.), b(n, 2.), c(n, 3.);
  const auto          start = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r)
    {
      for (std::size_t i = 0; i < n; ++i)
        a[i] = b[i] + 1.5 * c[i];
      asm volatile("" : : "r"(a.data()) : "memory"); // keep every sweep
    }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%.4f\n", 3. * sizeof(double) * n * repeats / seconds / 1e9); // GB/s
  return a[n / 2] == 6.5 ? 0 : 2;
}
