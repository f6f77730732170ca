#include <cstdio>
int main() { std::fprintf(stderr, "bench under construction\n"); return 1; }
