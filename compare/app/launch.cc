// stripcheck's launcher: build/stripcheck is this small program. It asks glibc's malloc for
// transparent huge pages and then runs the real front end (main.cc), which lies beside it
// as libexec/stripcheck, with the same arguments, in the same process (exec).
//
// Why: the FEM allocates and frees its factorisations level by level (the error bars'
// coarser meshes, CHOLMOD's supernodes, deal.II's sparse matrices), and on 4 KiB pages
// every fresh page is a fault: 74k faults in one N = 32 Mindlin run, and in a virtual
// machine each costs a trap. glibc's tunable glibc.malloc.hugetlb=1 makes malloc advise
// the kernel to back its heap with 2 MiB pages where the kernel allows it
// (/sys/kernel/mm/transparent_hugepage/enabled "madvise" or "always"; with "never" it does
// nothing): 16k faults in the same run, and its factorisation 0.55 against 0.71 s serial,
// 0.32-0.38 against 0.61-0.65 s per rank at np = 2 (measured 2026-12-17, README Speed).
// Tunables are read only when a program starts, before any of its code runs, so they
// cannot be set from main.cc itself; re-executing main.cc would load its 200 shared
// libraries twice (0.45 s), this launcher loads none of them.
//
// A tunable the caller set is kept (the caller's glibc.malloc.hugetlb wins); nothing else
// in the environment changes. Under mpirun the exec keeps the process id, so MPI sees one
// process per rank as before.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

int main(int argc, char **argv)
{
  (void)argc;
  const char *tunables = std::getenv("GLIBC_TUNABLES");
  std::string value    = tunables ? tunables : "";
  if (value.find("glibc.malloc.hugetlb") == std::string::npos)
    {
      value += (value.empty() ? "" : ":");
      value += "glibc.malloc.hugetlb=1";
      setenv("GLIBC_TUNABLES", value.c_str(), 1);
    }
  // The real program: libexec/stripcheck beside this file (not argv[0], which may be a
  // bare name found on PATH).
  char    self[4096];
  ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n <= 0)
    {
      std::fprintf(stderr, "stripcheck: internal error: cannot read /proc/self/exe (%s)\n", std::strerror(errno));
      return 7;
    }
  self[n]             = '\0';
  std::string  path   = self;
  const auto   slash  = path.rfind('/');
  const std::string real = path.substr(0, slash + 1) + "libexec/stripcheck";
  execv(real.c_str(), argv);
  std::fprintf(stderr, "stripcheck: internal error: cannot run %s (%s)\n", real.c_str(), std::strerror(errno));
  return 7;
}
