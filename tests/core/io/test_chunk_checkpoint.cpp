// ChunkCheckpoint: chunks come back bit for bit (NaN and infinities included), a checkpoint
// of another job or a damaged chunk file is refused with the file named, and a fresh run
// never silently overwrites an existing checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/ChunkCheckpoint.h"
#include "ScratchFolder.h"

using namespace spinscape::core;
namespace fs = std::filesystem;

namespace {
fs::path freshFolder(const std::string& name) {
    return spinscape::testing::scratchFile("ckpt_" + name);  // the checkpoint creates its folder
}
const nlohmann::json kJob = {{"grid", "test"}, {"dt", 0.01}, {"count", 3}};
}  // namespace

TEST(ChunkCheckpoint, ResumeReturnsTheRecordedChunksBitForBit) {
    const fs::path dir = freshFolder("roundtrip");
    const std::vector<double> a = {1.0, -0.0, std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::infinity(), 0.1 + 0.2};
    {
        ChunkCheckpoint c(dir, kJob, 4, false);
        EXPECT_EQ(c.finishedCount(), 0);
        c.record(2, a);
        c.record(0, {});
    }
    ChunkCheckpoint c(dir, kJob, 4, true);
    EXPECT_EQ(c.finishedCount(), 2);
    EXPECT_TRUE(c.finished(0));
    EXPECT_FALSE(c.finished(1));
    EXPECT_TRUE(c.finished(2));
    ASSERT_EQ(c.data(2).size(), a.size());
    EXPECT_EQ(std::memcmp(c.data(2).data(), a.data(), a.size() * sizeof(double)), 0);
    EXPECT_TRUE(c.data(0).empty());
}

TEST(ChunkCheckpoint, RefusesAnotherJobAFreshStartOverItAndDamage) {
    const fs::path dir = freshFolder("refuse");
    {
        ChunkCheckpoint c(dir, kJob, 4, false);
        c.record(1, {1.0, 2.0, 3.0});
    }
    EXPECT_THROW(ChunkCheckpoint(dir, kJob, 4, false), InputError);  // would lose the work
    nlohmann::json other = kJob;
    other["dt"] = 0.02;
    EXPECT_THROW(ChunkCheckpoint(dir, other, 4, true), InputError);
    EXPECT_THROW(ChunkCheckpoint(dir, kJob, 5, true), InputError);
    {
        std::fstream f(dir / "chunk-000001.bin", std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(30);
        f.put('\x7f');  // one flipped payload byte
    }
    try {
        ChunkCheckpoint c(dir, kJob, 4, true);
        FAIL() << "a damaged chunk was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("chunk-000001.bin"), std::string::npos) << e.what();
    }
}

TEST(ChunkCheckpoint, ResumeWithoutACheckpointStartsOne) {
    const fs::path dir = freshFolder("start");
    ChunkCheckpoint c(dir, kJob, 2, true);
    EXPECT_EQ(c.finishedCount(), 0);
    EXPECT_TRUE(fs::exists(dir / "manifest.json"));
}
