// A short, seeded, time-boxed run of one fuzz target without libFuzzer, so that the normal
// (gcc) build and CI can afford one per parser on every run (ctest label `slow`,
// docs/fuzzing.md). It mutates the seed corpus with the moves that found bugs here before
// (byte flips, cuts, repeats, splices) and with tokens that readers must survive (1e300,
// nan, a BOM, a Latin-1 byte, a bottom row 5 5 5 5). A finding is what it is under libFuzzer:
// a crash, an exception other than InputError (std::terminate), or a failed USCAL_FUZZ_CHECK.
// No sanitizer and no coverage feedback: the libFuzzer build stays the deep search.
//
// usage: fuzz_short_<target> SECONDS SEED CORPUS_DIR
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

const std::vector<std::string> kTokens = {"1e300",
                                          "-1e300",
                                          "nan",
                                          "NaN",
                                          "inf",
                                          "-inf",
                                          "1e99999",
                                          "0",
                                          "-0",
                                          "99999999999999999999",
                                          "0 0 0 1",
                                          "5 5 5 5",
                                          "0 0 0 0",
                                          "\xEF\xBB\xBF",
                                          "\xFC",
                                          "\xFF\xFE",
                                          std::string(1, '\0'),
                                          ",",
                                          "\n",
                                          "\r\n",
                                          "\"",
                                          "=",
                                          " = ",
                                          "<",
                                          ">",
                                          "/>",
                                          "&amp;",
                                          "{",
                                          "}",
                                          "[",
                                          "]",
                                          ":",
                                          "#",
                                          "OK",
                                          "INVALID",
                                          "DimSize = 70000 70000 1000000000",
                                          "ElementDataFile = LOCAL",
                                          "Transform"};

constexpr size_t kMaxSize = 1 << 16;

std::vector<std::string> ReadCorpus(const std::filesystem::path& folder) {
  std::vector<std::string> inputs;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::ifstream in(entry.path(), std::ios::binary);
    inputs.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return inputs;
}

void Mutate(std::string* input, const std::vector<std::string>& corpus, std::mt19937_64& rng) {
  auto below = [&rng](size_t n) { return n == 0 ? 0 : static_cast<size_t>(rng() % n); };
  const int moves = 1 + static_cast<int>(below(4));
  for (int m = 0; m < moves; ++m) {
    const size_t at = below(input->size() + 1);
    switch (below(7)) {
      case 0:  // flip a bit
        if (!input->empty()) (*input)[below(input->size())] ^= static_cast<char>(1 << below(8));
        break;
      case 1:  // a random byte
        input->insert(at, 1, static_cast<char>(below(256)));
        break;
      case 2:  // cut a range
        input->erase(at, below(32) + 1);
        break;
      case 3:  // repeat a range
        if (at < input->size()) input->insert(at, input->substr(at, below(64) + 1));
        break;
      case 4:  // a token
        input->insert(at, kTokens[below(kTokens.size())]);
        break;
      case 5: {  // a number replaced by a token
        const size_t digit = input->find_first_of("0123456789", at);
        if (digit != std::string::npos) {
          const size_t end = input->find_first_not_of("0123456789.-+e", digit);
          input->replace(digit, (end == std::string::npos ? input->size() : end) - digit,
                         kTokens[below(12)]);
        }
        break;
      }
      default: {  // splice another seed's tail
        const std::string& other = corpus[below(corpus.size())];
        input->resize(at);
        input->append(other, below(other.size() + 1), std::string::npos);
      }
    }
    if (input->size() > kMaxSize) input->resize(kMaxSize);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s SECONDS SEED CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const double seconds = std::atof(argv[1]);
  std::mt19937_64 rng(std::strtoull(argv[2], nullptr, 10));
  const std::vector<std::string> corpus = ReadCorpus(argv[3]);
  if (corpus.empty()) {
    std::fprintf(stderr, "%s: no seed inputs in %s\n", argv[0], argv[3]);
    return 2;
  }
  auto run = [](const std::string& input) {
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());
  };
  for (const std::string& input : corpus) run(input);
  const auto stop = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  long long runs = 0;
  while (std::chrono::steady_clock::now() < stop) {
    std::string input = corpus[rng() % corpus.size()];
    Mutate(&input, corpus, rng);
    run(input);
    ++runs;
  }
  std::printf("%s: %lld inputs in %.0f s from %zu seeds, 0 findings\n", argv[0], runs, seconds,
              corpus.size());
  return 0;
}
