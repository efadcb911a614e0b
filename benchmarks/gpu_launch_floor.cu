// The floor under a GPU step made of dependent kernels (ch2's step is two): the time per step of
// CUDA graphs of 256 steps whose kernels do nothing but read what the kernel before wrote and
// write one value per thread, with and without programmatic dependent launch (PDL, sm_90), for
// the thread counts of the ch2 cases. It says how much of a measured step is the cost of its
// kernel boundaries and how much is the kernels' own work (docs/benchmarks.md, session 22).
// Standalone, no CMake:
//   nvcc -O3 -arch=sm_90 -std=c++20 -o gpu_launch_floor benchmarks/gpu_launch_floor.cu
//   ./gpu_launch_floor
#include <cuda_runtime.h>

#include <cstdio>
#include <cstdlib>

#define CHECK(call)                                                                        \
  do {                                                                                     \
    const cudaError_t e = (call);                                                          \
    if (e != cudaSuccess) {                                                                \
      std::fprintf(stderr, "%s: %s\n", #call, cudaGetErrorString(e));                      \
      std::exit(1);                                                                        \
    }                                                                                      \
  } while (0)

// One kernel of a step: wait for the kernel before (PDL), then out[i] = in[partner(i)] + 1, the
// shape of the step's dependent loads (a partner's value written by the kernel before).
__global__ void stage(const double* __restrict__ in, double* __restrict__ out, unsigned n,
                      int loads) {
#if __CUDA_ARCH__ >= 900
  asm volatile("griddepcontrol.wait;" ::: "memory");
  asm volatile("griddepcontrol.launch_dependents;" ::: "memory");
#endif
  const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  double value = 1.0;
  unsigned at = i;
  for (int k = 0; k < loads; ++k) {  // a chain of `loads` dependent loads
    at = (at * 7u + 13u) % n;
    value += in[at];
    at += unsigned(value) & 1u;  // the next address depends on the loaded value
  }
  out[i] = value;
}

double time_per_step(unsigned n, int block, int kernels, int loads, bool pdl, double* a, double* b,
                     cudaStream_t stream) {
  constexpr int kSteps = 256;
  cudaGraph_t graph;
  cudaGraphExec_t exec;
  CHECK(cudaStreamBeginCapture(stream, cudaStreamCaptureModeThreadLocal));
  double* buffer[2] = {a, b};
  int k = 0;
  for (int s = 0; s < kSteps; ++s)
    for (int j = 0; j < kernels; ++j, ++k) {
      cudaLaunchAttribute attribute{};
      attribute.id = cudaLaunchAttributeProgrammaticStreamSerialization;
      attribute.val.programmaticStreamSerializationAllowed = 1;
      cudaLaunchConfig_t config{};
      config.gridDim = dim3((n + block - 1) / block);
      config.blockDim = dim3(block);
      config.stream = stream;
      config.attrs = pdl ? &attribute : nullptr;
      config.numAttrs = pdl ? 1 : 0;
      CHECK(cudaLaunchKernelEx(&config, stage, (const double*)buffer[k % 2], buffer[(k + 1) % 2], n,
                               loads));
    }
  CHECK(cudaStreamEndCapture(stream, &graph));
  CHECK(cudaGraphInstantiate(&exec, graph, 0));
  for (int w = 0; w < 5; ++w) CHECK(cudaGraphLaunch(exec, stream));  // warm up
  cudaEvent_t begin, end;
  CHECK(cudaEventCreate(&begin));
  CHECK(cudaEventCreate(&end));
  constexpr int kLaunches = 100;
  CHECK(cudaEventRecord(begin, stream));
  for (int r = 0; r < kLaunches; ++r) CHECK(cudaGraphLaunch(exec, stream));
  CHECK(cudaEventRecord(end, stream));
  CHECK(cudaEventSynchronize(end));
  float ms = 0;
  CHECK(cudaEventElapsedTime(&ms, begin, end));
  CHECK(cudaEventDestroy(begin));
  CHECK(cudaEventDestroy(end));
  CHECK(cudaGraphExecDestroy(exec));
  CHECK(cudaGraphDestroy(graph));
  return 1e3 * ms / (double(kLaunches) * kSteps);
}

int main() {
  cudaDeviceProp prop;
  CHECK(cudaGetDeviceProperties(&prop, 0));
  std::printf("# %s, %d SMs; µs per step of graphs of 256 steps (100 launches)\n", prop.name,
              prop.multiProcessorCount);
  std::printf("threads,block,kernels_per_step,dependent_loads,pdl,us_per_step\n");
  cudaStream_t stream;
  CHECK(cudaStreamCreateWithFlags(&stream, cudaStreamNonBlocking));
  constexpr unsigned kMax = 60000;
  double *a, *b;
  CHECK(cudaMalloc(&a, kMax * sizeof(double)));
  CHECK(cudaMalloc(&b, kMax * sizeof(double)));
  CHECK(cudaMemset(a, 0, kMax * sizeof(double)));
  CHECK(cudaMemset(b, 0, kMax * sizeof(double)));
  for (unsigned n : {6000u, 20000u, 60000u})
    for (int block : {32, 128})
      for (int kernels : {1, 2})
        for (int loads : {0, 1, 3})
          for (int pdl : {0, 1})
            std::printf("%u,%d,%d,%d,%d,%.3f\n", n, block, kernels, loads, pdl,
                        time_per_step(n, block, kernels, loads, pdl, a, b, stream));
  CHECK(cudaFree(a));
  CHECK(cudaFree(b));
  CHECK(cudaStreamDestroy(stream));
  return 0;
}
