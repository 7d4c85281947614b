// LeakSanitizer suppressions for the tests that run CBC, compiled into them (LSan
// calls this hook when it is built with -fsanitize=address; otherwise it is
// unused). CBC 2.10.8, through its C interface, leaks the row cuts it clones
// during a solve, and CbcMain1, stopped by our callback after its
// preprocessing (solvers/mip/reference/cbc.cpp, stop_at_deadline), leaks the
// clone of the solver it made for the preprocessed model (allocated in
// libOsiClp; we never clone a solver). Nothing of ours is suppressed.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOsi.so\n"
         "leak:libOsiClp.so\n"
         "leak:libCbc.so\n"
         "leak:libCbcSolver.so\n"
         "leak:libCgl.so\n"
         "leak:libClp.so\n"
         "leak:libCoinUtils.so\n";
}
