#include <hevsim/hevsim.hpp>

#include <cstdio>

int main() {
    std::printf("hevsim %s\n", hevsim::version_string());
    return 0;
}
