# The two commands of the README, and a few more for developers.
#   make demo    install what is missing, build, render the sample avatar to out/
#   make test    install what is missing, build, run every test
#   make bench   build optimised and print the benchmark table
#   make sanitize  build with ASan+UBSan and run every test (a small quarantine, so the
#                  bounded-memory test measures our memory, not ASan's freed-block cache; a
#                  test function may take 30 minutes, not QtTest's 5: the shoulder measure over
#                  every sample gesture takes about 5 in an instrumented debug build)
#   make train   retrain the frame classifiers of recorded speech (samples/speech/visemes_{en,zh}.model)
#   make fuzz    build the libFuzzer targets (clang, ASan+UBSan) and run each for FUZZ_SECONDS
#                (default 60); crashes land in tests/corpus/, which make test replays

BUILD     ?= build
BUILD_REL ?= build-release
BUILD_SAN ?= build-sanitize
BUILD_FUZZ ?= build-fuzz
FUZZ_SECONDS ?= 60
JOBS      ?= $(shell nproc)

.PHONY: all setup build demo test bench sanitize fuzz train clean

all: build

setup:
	@scripts/setup.sh

# Configure once; later runs only rebuild what changed.
$(BUILD)/build.ninja: | setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: setup $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: setup
	cmake -S . -B $(BUILD_REL) -G Ninja -DCMAKE_BUILD_TYPE=Release -DAVATARA_BUILD_TESTS=OFF
	cmake --build $(BUILD_REL) -j $(JOBS) --target avatara_bench avatara_editor_bench avatara_live_help_bench
	xvfb-run -a $(BUILD_REL)/bench/avatara_bench --benchmark_counters_tabular=true
	QT_QPA_PLATFORM=xcb xvfb-run -a $(BUILD_REL)/bench/avatara_editor_bench --benchmark_counters_tabular=true
	$(BUILD_REL)/bench/avatara_live_help_bench --benchmark_counters_tabular=true

sanitize: setup
	cmake -S . -B $(BUILD_SAN) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DAVATARA_SANITIZE=ON -DAVATARA_BUILD_BENCH=OFF
	cmake --build $(BUILD_SAN) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=0:quarantine_size_mb=8 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  QTEST_FUNCTION_TIMEOUT=1800000 ctest --test-dir $(BUILD_SAN) --output-on-failure -j $(JOBS)

# Every code path instrumented (CMAKE_CXX_FLAGS), so coverage reaches into the libraries; the
# normal build makes the seeds (a schedule, a motion database) with the avatara command.
fuzz: build
	CC=clang CXX=clang++ cmake -S . -B $(BUILD_FUZZ) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAVATARA_FUZZ=ON \
	  -DAVATARA_BUILD_TESTS=OFF -DAVATARA_BUILD_BENCH=OFF \
	  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer"
	cmake --build $(BUILD_FUZZ) -j $(JOBS) --target avatara_fuzzers
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=0 \
	  scripts/fuzz.sh $(BUILD_FUZZ) $(BUILD)/apps/avatara/avatara $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# The frame classifier of recorded speech (docs/recorded-speech.md): trained on what espeak-ng
# says with its own phoneme times (ten deliveries of each sentence: voice variants, rates,
# pitches, noise, rooms, a phone line) and, for English, on four more deliveries of each by
# flite's voices (other speakers, with flite's segment times) and the real voice prompts of
# asterisk-core-sounds-en-wav that the tests do not hold out; seeded, about ten minutes for
# English and five for Mandarin; writes the models the sample avatar names. The English model
# carries a prior for closed lips (--closure-bias 2, docs/recorded-speech.md); the Mandarin one none.
train: build
	$(BUILD)/apps/train-visemes/avatara-train-visemes --sentences tests/data/behaviour/en.tsv \
	  --map samples/speech/phonemes_en.xml --out samples/speech/visemes_en.model --seed 1 --epochs 14 --hidden 384,256 --context 8 --flite 4 \
	  --closure-bias 2
	$(BUILD)/apps/train-visemes/avatara-train-visemes --lang zh --sentences tests/data/behaviour/zh.tsv \
	  --map samples/speech/phonemes_zh.xml --out samples/speech/visemes_zh.model --seed 1 --epochs 14 --hidden 256,256 --context 8

clean:
	rm -rf $(BUILD) $(BUILD_REL) $(BUILD_SAN) $(BUILD_FUZZ) out
