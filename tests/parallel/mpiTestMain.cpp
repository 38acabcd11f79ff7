// The Catch2 main of the tests run under mpiexec: MPI around the session; a test that fails on
// any rank fails the job (mpiexec returns non-zero when one rank does).
#define CATCH_CONFIG_RUNNER
#include "parallel/communicator.hpp"

#include <catch2/catch.hpp>

int main(int argc, char** argv)
{
    sph::MpiSession session(argc, argv);
    return Catch::Session().run(argc, argv);
}
