#include "core/session/batch_job_component.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "core/util/errors.h"
#include "tests/core/session/stepped_job_runner.h"

namespace uscal {
namespace {

using testing::SteppedJobRunner;

// Work that reports progress for `steps` steps and stops early when cancelled.
BatchJobComponent::Work CountingWork(int steps) {
  return [steps](JobControl* control) {
    for (int i = 0; i < steps; ++i) {
      if (Cancelled(control)) return JobOutcome::Cancelled();
      ReportProgress(control, "counting", i + 1, steps);
    }
    return JobOutcome::Succeeded();
  };
}

TEST(BatchJobComponentTest, RunsWorkReportsProgressAndFinishes) {
  SteppedJobRunner runner;
  BatchJobComponent job("TestJob", &runner);
  std::vector<int64_t> progress;
  job.SetProgressObserver([&](const JobProgress& p) { progress.push_back(p.done); });
  JobOutcome seen = JobOutcome::Failed("not finished");
  ASSERT_TRUE(job.RequestStart(CountingWork(3), [&](const JobOutcome& o) { seen = o; }));
  EXPECT_EQ(job.state(), JobState::kRunning);
  EXPECT_TRUE(job.busy());
  runner.Finish();
  EXPECT_EQ(job.state(), JobState::kSucceeded);
  EXPECT_EQ(seen.kind, JobOutcome::Kind::kSucceeded);
  EXPECT_EQ(progress, (std::vector<int64_t>{1, 2, 3}));
  EXPECT_EQ(job.progress().total, 3);
}

TEST(BatchJobComponentTest, CancelStopsTheWork) {
  SteppedJobRunner runner;
  BatchJobComponent job("TestJob", &runner);
  JobOutcome seen;
  ASSERT_TRUE(job.RequestStart(CountingWork(1000), [&](const JobOutcome& o) { seen = o; }));
  ASSERT_TRUE(job.RequestCancel());
  EXPECT_EQ(job.state(), JobState::kCancelling);
  runner.Finish();
  EXPECT_EQ(job.state(), JobState::kCancelled);
  EXPECT_EQ(seen.kind, JobOutcome::Kind::kCancelled);
  EXPECT_EQ(job.progress().done, 0);  // it stopped before its first step
}

TEST(BatchJobComponentTest, ThrowingWorkIsAFailureWithItsMessage) {
  InlineJobRunner runner;
  BatchJobComponent job("TestJob", &runner);
  JobOutcome seen;
  job.RequestStart([](JobControl*) -> JobOutcome { ThrowInputError("scan.mha", 3, "bad key"); },
                   [&](const JobOutcome& o) { seen = o; });
  EXPECT_EQ(job.state(), JobState::kFailed);
  EXPECT_EQ(seen.kind, JobOutcome::Kind::kFailed);
  EXPECT_EQ(seen.message, "scan.mha:3: bad key");
  // An unexpected exception is a failure too, named as an internal error.
  job.RequestStart([](JobControl*) -> JobOutcome { throw std::runtime_error("oops"); },
                   [&](const JobOutcome& o) { seen = o; });
  EXPECT_EQ(job.state(), JobState::kFailed);
  EXPECT_NE(seen.message.find("internal error: oops"), std::string::npos);
}

TEST(BatchJobComponentTest, OutcomeAfterDestructionIsDropped) {
  SteppedJobRunner runner;
  bool finished = false;
  {
    BatchJobComponent job("TestJob", &runner);
    job.RequestStart(CountingWork(2), [&](const JobOutcome&) { finished = true; });
  }
  runner.Finish();  // must not touch the destroyed component
  EXPECT_FALSE(finished);
}

// Drives the machine into `target` through its public requests and real work outcomes.
void DriveTo(JobState target, BatchJobComponent* job, SteppedJobRunner* runner) {
  auto outcome_work = [](JobOutcome outcome) {
    return [outcome](JobControl*) { return outcome; };
  };
  switch (target) {
    case JobState::kIdle: return;
    case JobState::kRunning: job->RequestStart(CountingWork(1), nullptr); return;
    case JobState::kCancelling:
      job->RequestStart(CountingWork(1), nullptr);
      job->RequestCancel();
      return;
    case JobState::kSucceeded:
      job->RequestStart(outcome_work(JobOutcome::Succeeded()), nullptr);
      break;
    case JobState::kFailed:
      job->RequestStart(outcome_work(JobOutcome::Failed("no")), nullptr);
      break;
    case JobState::kCancelled:
      job->RequestStart(CountingWork(1), nullptr);
      job->RequestCancel();
      break;
  }
  runner->Finish();
}

TEST(BatchJobComponentTest, EveryStateAcceptsExactlyItsTableInputs) {
  const std::vector<JobState> states = {JobState::kIdle,      JobState::kRunning,
                                        JobState::kCancelling, JobState::kSucceeded,
                                        JobState::kFailed,    JobState::kCancelled};
  const std::vector<JobInput> inputs = {JobInput::kRequestStart, JobInput::kRequestCancel,
                                        JobInput::kWorkSucceeded, JobInput::kWorkFailed,
                                        JobInput::kWorkCancelled};
  // The design (batch_job_component.h), written out independently of the table.
  const std::set<std::pair<JobState, JobInput>> valid = {
      {JobState::kIdle, JobInput::kRequestStart},
      {JobState::kSucceeded, JobInput::kRequestStart},
      {JobState::kFailed, JobInput::kRequestStart},
      {JobState::kCancelled, JobInput::kRequestStart},
      {JobState::kRunning, JobInput::kRequestCancel},
      {JobState::kRunning, JobInput::kWorkSucceeded},
      {JobState::kRunning, JobInput::kWorkFailed},
      {JobState::kRunning, JobInput::kWorkCancelled},
      {JobState::kCancelling, JobInput::kWorkSucceeded},
      {JobState::kCancelling, JobInput::kWorkFailed},
      {JobState::kCancelling, JobInput::kWorkCancelled}};
  for (JobState state : states) {
    SteppedJobRunner runner;
    BatchJobComponent job("TestJob", &runner);
    DriveTo(state, &job, &runner);
    ASSERT_EQ(job.state(), state) << job.machine().StateName(state);
    for (JobInput input : inputs) {
      EXPECT_EQ(job.Accepts(input), valid.count({state, input}) == 1)
          << job.machine().StateName(state) << " / " << job.machine().InputName(input);
    }
  }
  // Every transition of the table was exercised above by DriveTo or is listed as valid.
  SteppedJobRunner runner;
  BatchJobComponent job("TestJob", &runner);
  EXPECT_EQ(job.machine().table().size(), valid.size());
}

TEST(BatchJobComponentTest, InvalidRequestsAreRejectedAndReported) {
  SteppedJobRunner runner;
  BatchJobComponent job("TestJob", &runner);
  std::vector<std::string> rejected;
  job.SetRejectionObserver([&](JobState s, JobInput i) {
    rejected.push_back(job.machine().StateName(s) + "/" + job.machine().InputName(i));
  });
  EXPECT_FALSE(job.RequestCancel());  // nothing to cancel
  EXPECT_EQ(job.state(), JobState::kIdle);
  ASSERT_TRUE(job.RequestStart(CountingWork(2), nullptr));
  bool second_finished = false;
  EXPECT_FALSE(job.RequestStart(CountingWork(2), [&](const JobOutcome&) { second_finished = true; }));
  EXPECT_EQ(job.state(), JobState::kRunning);
  job.RequestCancel();
  EXPECT_FALSE(job.RequestCancel());  // already cancelling
  runner.Finish();
  EXPECT_FALSE(second_finished);
  EXPECT_EQ(rejected, (std::vector<std::string>{"Idle/RequestCancel", "Running/RequestStart",
                                                "Cancelling/RequestCancel"}));
}

TEST(BatchJobComponentTest, ResultArrivingAfterCancelIsKept) {
  SteppedJobRunner runner;
  BatchJobComponent job("TestJob", &runner);
  job.RequestStart([](JobControl*) { return JobOutcome::Succeeded(); }, nullptr);
  job.RequestCancel();
  runner.Finish();
  EXPECT_EQ(job.state(), JobState::kSucceeded);
}

}  // namespace
}  // namespace uscal
