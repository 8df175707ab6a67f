// The cost of adrc-mpi's messages (docs/scaling.md): the round trip of one chunk between two
// ranks, a request carrying the results of a chunk of g runs of c configurations
// (g · c · kWireResultBytes) answered by the next chunk's samples (g · kWireSampleBytes), as
// MpiRunEvaluator and ServeBatches exchange them (mpi_protocol.h). Run as
//   mpirun -n 2 build/adrc_mpi_message_bench
// and it prints, per (g, c), the bytes each way and the mean round trip [µs].
#include <mpi.h>

#include <cstdio>
#include <vector>

#include "src/distributed/mpi_protocol.h"
#include "src/distributed/wire_format.h"

namespace {

using adrc::distributed::kTagRequest;
using adrc::distributed::kTagWork;

double RoundTripMicroseconds(int rank, std::size_t request_bytes, std::size_t reply_bytes,
                             int repeats) {
  std::vector<char> request(request_bytes, 1), reply(reply_bytes, 2);
  MPI_Barrier(MPI_COMM_WORLD);
  const double t0 = MPI_Wtime();
  for (int k = 0; k < repeats; ++k) {
    if (rank == 1) {
      MPI_Send(request.data(), static_cast<int>(request.size()), MPI_BYTE, 0, kTagRequest,
               MPI_COMM_WORLD);
      MPI_Recv(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 0, kTagWork, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
    } else {
      MPI_Recv(request.data(), static_cast<int>(request.size()), MPI_BYTE, 1, kTagRequest,
               MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 1, kTagWork, MPI_COMM_WORLD);
    }
  }
  return (MPI_Wtime() - t0) / repeats * 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks != 2) {
    if (rank == 0) std::fprintf(stderr, "run on exactly 2 ranks: mpirun -n 2 %s\n", argv[0]);
    MPI_Finalize();
    return 1;
  }
  if (rank == 0) {
    std::printf("bytes per run: %zu (sample, to the worker) + %zu per configuration (result)\n",
                adrc::distributed::kWireSampleBytes, adrc::distributed::kWireResultBytes);
    std::printf("%6s %6s %12s %12s %16s\n", "runs", "configs", "request [B]", "reply [B]",
                "round trip [us]");
  }
  for (std::size_t g : {1, 4, 16, 64}) {
    for (std::size_t c : {1, 4}) {
      const std::size_t request =
          sizeof(adrc::distributed::RequestHeader) + g * c * adrc::distributed::kWireResultBytes;
      const std::size_t reply =
          sizeof(adrc::distributed::WorkHeader) + g * adrc::distributed::kWireSampleBytes;
      RoundTripMicroseconds(rank, request, reply, 100);  // warm-up
      const double us = RoundTripMicroseconds(rank, request, reply, 2000);
      if (rank == 0) std::printf("%6zu %6zu %12zu %12zu %16.1f\n", g, c, request, reply, us);
    }
  }
  MPI_Finalize();
  return 0;
}
