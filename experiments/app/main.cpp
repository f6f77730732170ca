#include <cstdio>
int main() { std::fprintf(stderr, "orbifold: CLI under construction\n"); return 1; }
