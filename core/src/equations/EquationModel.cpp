#include "spinscape/core/equations/EquationModel.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <fstream>
#include <random>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/InputFile.h"
#include "spinscape/core/equations/EquationEvaluator.h"
#include "spinscape/core/equations/EquationJson.h"

namespace spinscape::core {
namespace {

std::atomic<std::uint64_t> next_model_id{1};

// Per-thread compiled copies of the models this thread evaluates. muparser parsers hold
// pointers to their variables and keep their stack inside, so one parser can't serve two
// threads. Keys are model ids (never reused), so a slot left by a destroyed model is never
// mistaken for a live one; it is simply evicted later. Evaluators own everything they use.
struct EvaluatorSlot {
    std::uint64_t model_id = 0;
    std::uint64_t last_use = 0;
    std::unique_ptr<EquationEvaluator> evaluator;
};
constexpr std::size_t kSlotsPerThread = 16;

// Trivially destructible, so still readable while the main thread's statics are destroyed
// (after its thread_local cache): a model held in a static registry must not touch the cache.
thread_local bool thread_cache_alive = false;

struct ThreadCache {
    ThreadCache() { thread_cache_alive = true; }
    ~ThreadCache() { thread_cache_alive = false; }
    ThreadCache(const ThreadCache&) = delete;
    ThreadCache& operator=(const ThreadCache&) = delete;
    std::array<EvaluatorSlot, kSlotsPerThread> slots;
    std::uint64_t clock = 0;
    std::size_t last = 0;
};
thread_local ThreadCache thread_cache;

// Fixed seed: load-time checks sample the same points on every run.
constexpr std::uint64_t kCheckSeed = 0x5eed5ca9e;

}  // namespace

EquationModel::EquationModel(EquationSpec spec) : spec_(std::move(spec)), id_(next_model_id++) {
    states_ = spec_.states;
    parameters_ = spec_.parameters;
    outputs_ = spec_.outputs;
    symmetries_ = spec_.symmetries;
    // Compile once here (errors surface at load) and keep it as this thread's copy.
    auto first = std::make_unique<EquationEvaluator>(spec_);
    std::mt19937_64 rng(kCheckSeed);
    first->checkDenominators(spec_, rng);
    verifyEquationClaims(*first, spec_, rng);
    ThreadCache& cache = thread_cache;
    auto& slot =
        *std::min_element(cache.slots.begin(), cache.slots.end(),
                          [](const auto& a, const auto& b) { return a.last_use < b.last_use; });
    slot.model_id = id_;
    slot.last_use = ++cache.clock;
    slot.evaluator = std::move(first);
    cache.last = static_cast<std::size_t>(&slot - cache.slots.data());
}

EquationModel::~EquationModel() {
    // Free this thread's copy now; other threads' copies are evicted as their caches turn over
    // (ids are never reused, so they can't be mistaken for a later model).
    if (!thread_cache_alive) return;
    for (auto& slot : thread_cache.slots) {
        if (slot.model_id == id_) {
            slot.evaluator.reset();
            slot.model_id = 0;
            slot.last_use = 0;
        }
    }
}

EquationEvaluator& EquationModel::evaluator() const {
    ThreadCache& cache = thread_cache;
    if (cache.slots[cache.last].model_id == id_) return *cache.slots[cache.last].evaluator;
    for (std::size_t i = 0; i < kSlotsPerThread; ++i) {
        if (cache.slots[i].model_id == id_) {
            cache.last = i;
            cache.slots[i].last_use = ++cache.clock;
            return *cache.slots[i].evaluator;
        }
    }
    // First call on this thread (or evicted): compile a private copy. The spec was checked
    // at load, so compilation cannot fail here.
    auto& slot =
        *std::min_element(cache.slots.begin(), cache.slots.end(),
                          [](const auto& a, const auto& b) { return a.last_use < b.last_use; });
    slot.evaluator = std::make_unique<EquationEvaluator>(spec_);
    slot.model_id = id_;
    slot.last_use = ++cache.clock;
    cache.last = static_cast<std::size_t>(&slot - cache.slots.data());
    return *slot.evaluator;
}

void EquationModel::evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const {
    EquationEvaluator& ev = evaluator();
    ev.setPoint(x, p);
    ev.rhs(f);
}

void EquationModel::jacobianState(ConstVectorRef x, ConstVectorRef p, MatrixRef J) const {
    EquationEvaluator& ev = evaluator();
    ev.setPoint(x, p);
    if (ev.hasExplicitStateJacobian()) {
        ev.explicitStateJacobian(J);
    } else {
        ev.differencedStateJacobian(J);
    }
}

void EquationModel::jacobianParameters(ConstVectorRef x, ConstVectorRef p, MatrixRef Jp) const {
    EquationEvaluator& ev = evaluator();
    ev.setPoint(x, p);
    if (ev.hasExplicitParameterJacobian()) {
        ev.explicitParameterJacobian(Jp);
        return;
    }
    for (Eigen::Index k = 0; k < parameterCount(); ++k) ev.differencedParameterColumn(k, Jp.col(k));
}

void EquationModel::jacobianParameter(ConstVectorRef x, ConstVectorRef p, Eigen::Index k,
                                      VectorRef df_dpk) const {
    EquationEvaluator& ev = evaluator();
    ev.setPoint(x, p);
    if (ev.hasExplicitParameterJacobian()) {
        ev.explicitParameterColumn(k, df_dpk);
    } else {
        ev.differencedParameterColumn(k, df_dpk);
    }
}

void EquationModel::evaluateOutputs(ConstVectorRef x, ConstVectorRef p, VectorRef y) const {
    EquationEvaluator& ev = evaluator();
    ev.setPoint(x, p);
    ev.outputs(y);
}

std::unique_ptr<EquationModel> parseEquationModel(const nlohmann::json& document,
                                                  const std::string& source_name) {
    return std::make_unique<EquationModel>(parseEquationSpec(document, source_name));
}

std::unique_ptr<EquationModel> loadEquationModel(const std::filesystem::path& json) {
    const std::string source = json.string();
    return parseEquationModel(parseJsonDocument(readInputFile(json, "equation model file"), source), source);
}

}  // namespace spinscape::core
