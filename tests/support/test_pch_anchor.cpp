// Owner of the tests' precompiled header (cmake/GraspkitTesting.cmake): an executable, so the
// header is compiled with the same position-independent-executable flags as the tests that
// reuse it (GCC refuses a header precompiled with -fPIC in a -fPIE translation unit).
int main() { return 0; }
