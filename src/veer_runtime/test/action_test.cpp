// Action servers and clients: goals accepted and rejected, feedback, the three ends, cancel as
// rcl_action answers it, several goals, result expiry; in one process with DDS off (lockstep)
// and between two participants over DDS.
#include <gtest/gtest.h>

#include <nav2_msgs/action/wait.hpp>
#include <optional>
#include <vector>

#include "veer_runtime/action_client.hpp"
#include "veer_runtime/action_server.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/testing.hpp"

namespace veer {
namespace {

using Wait = nav2_msgs::action::Wait;
using Handle = ServerGoalHandle<Wait>;
using Client = ActionClient<Wait>;

Wait::Goal wait_goal(int32_t seconds) {
  Wait::Goal g;
  g.time().sec(seconds);
  return g;
}

Wait::Result result_with(uint16_t code) {
  Wait::Result r;
  r.error_code(code);
  return r;
}

// A server that accepts goals of at most 100 s, keeps the handles it was given, and accepts
// cancels unless told not to.
struct Server {
  Server(Node& node, const std::string& name, ActionServerOptions options = {}) {
    server = create_action_server<Wait>(
        node, name,
        [](const GoalId&, const Wait::Goal& g) {
          return g.time().sec() <= 100 ? GoalResponse::Accept : GoalResponse::Reject;
        },
        [this](const std::shared_ptr<Handle>&) {
          return accept_cancel ? CancelResponse::Accept : CancelResponse::Reject;
        },
        [this](const std::shared_ptr<Handle>& h) {
          h->execute();
          handles.push_back(h);
        },
        options);
  }
  std::shared_ptr<ActionServer<Wait>> server;
  std::vector<std::shared_ptr<Handle>> handles;
  bool accept_cancel{true};
};

// What a client saw of one goal.
struct Seen {
  std::optional<Client::GoalAnswer> answer;
  std::vector<int32_t> feedback;
  std::optional<Client::WrappedResult> result;
};

Client::SendGoalOptions options_into(Seen& seen) {
  Client::SendGoalOptions o;
  o.goal_response = [&seen](const Client::GoalAnswer& a) { seen.answer = a; };
  o.feedback = [&seen](const GoalId&, const Wait::Feedback& f) {
    seen.feedback.push_back(f.time_left().sec());
  };
  o.result = [&seen](const Client::WrappedResult& r) { seen.result = r; };
  return o;
}

std::optional<action_msgs::srv::CancelGoal_Response> cancel_answer;
ActionClientBase::CancelCallback keep_cancel_answer() {
  cancel_answer.reset();
  return [](const action_msgs::srv::CancelGoal_Response& r) { cancel_answer = r; };
}

class LockstepAction : public ::testing::Test {
 protected:
  LockstepAction() {
    ContextOptions o;
    o.dds_enabled = false;
    ctx_ = Context::create(o);
    ctx_->time_source()->set_active(true);
    ctx_->time_source()->set_sim_time(Time::from_seconds(10.0));
    node_ = std::make_unique<Node>(ctx_, testing::node_options("navigator"));
  }
  void settle() { ctx_->executor().spin_until_idle(); }

  std::shared_ptr<Context> ctx_;
  std::unique_ptr<Node> node_;
};

TEST_F(LockstepAction, GoalFeedbackAndSuccess) {
  Server s(*node_, "wait");
  auto client = create_action_client<Wait>(*node_, "/wait");
  EXPECT_EQ(s.server->name(), "/wait");
  EXPECT_TRUE(client->action_server_is_ready());
  Seen seen;
  const GoalId id = client->async_send_goal(wait_goal(5), options_into(seen));
  settle();
  ASSERT_TRUE(seen.answer.has_value());
  EXPECT_TRUE(seen.answer->accepted);
  EXPECT_EQ(seen.answer->stamp, Time::from_seconds(10.0));
  ASSERT_EQ(s.handles.size(), 1u);
  EXPECT_EQ(s.handles[0]->goal_id(), id);
  EXPECT_EQ(s.handles[0]->goal().time().sec(), 5);
  EXPECT_EQ(s.handles[0]->status(), GoalStatus::Executing);
  EXPECT_EQ(client->last_status(id), GoalStatus::Executing);

  Wait::Feedback f;
  f.time_left().sec(3);
  s.handles[0]->publish_feedback(f);
  f.time_left().sec(1);
  s.handles[0]->publish_feedback(f);
  settle();
  EXPECT_EQ(seen.feedback, (std::vector<int32_t>{3, 1}));
  EXPECT_FALSE(seen.result.has_value());  // get_result waits for the end

  s.handles[0]->succeed(result_with(0));
  settle();
  ASSERT_TRUE(seen.result.has_value());
  EXPECT_EQ(seen.result->status, GoalStatus::Succeeded);
  EXPECT_EQ(seen.result->goal_id, id);
  EXPECT_EQ(client->last_status(id), GoalStatus::Succeeded);
  EXPECT_FALSE(s.handles[0]->is_active());
}

TEST_F(LockstepAction, RejectedGoalIsNeverTracked) {
  Server s(*node_, "wait");
  auto client = create_action_client<Wait>(*node_, "wait");
  Seen seen;
  client->async_send_goal(wait_goal(1000), options_into(seen));
  settle();
  ASSERT_TRUE(seen.answer.has_value());
  EXPECT_FALSE(seen.answer->accepted);
  EXPECT_FALSE(seen.result.has_value());
  EXPECT_EQ(s.server->goal_count(), 0u);
  EXPECT_TRUE(s.handles.empty());
}

TEST_F(LockstepAction, AbortEndsTheGoalWithItsResult) {
  Server s(*node_, "wait");
  auto client = create_action_client<Wait>(*node_, "wait");
  Seen seen;
  client->async_send_goal(wait_goal(5), options_into(seen));
  settle();
  ASSERT_EQ(s.handles.size(), 1u);
  s.handles[0]->abort(result_with(7));
  settle();
  ASSERT_TRUE(seen.result.has_value());
  EXPECT_EQ(seen.result->status, GoalStatus::Aborted);
  EXPECT_EQ(seen.result->result.error_code(), 7);
}

TEST_F(LockstepAction, CancelMovesToCancelingThenCanceled) {
  Server s(*node_, "wait");
  auto client = create_action_client<Wait>(*node_, "wait");
  Seen seen;
  const GoalId id = client->async_send_goal(wait_goal(5), options_into(seen));
  settle();
  client->async_cancel_goal(id, keep_cancel_answer());
  settle();
  ASSERT_TRUE(cancel_answer.has_value());
  EXPECT_EQ(cancel_answer->return_code(), 0);
  ASSERT_EQ(cancel_answer->goals_canceling().size(), 1u);
  EXPECT_EQ(cancel_answer->goals_canceling()[0].goal_id().uuid(), id);
  EXPECT_TRUE(s.handles[0]->is_canceling());
  EXPECT_EQ(client->last_status(id), GoalStatus::Canceling);

  // A second cancel of a goal already canceling: not cancelable, as rcl_action answers.
  client->async_cancel_goal(id, keep_cancel_answer());
  settle();
  ASSERT_TRUE(cancel_answer.has_value());
  EXPECT_EQ(cancel_answer->return_code(), static_cast<int8_t>(CancelReturnCode::GoalTerminated));

  s.handles[0]->canceled(result_with(0));
  settle();
  ASSERT_TRUE(seen.result.has_value());
  EXPECT_EQ(seen.result->status, GoalStatus::Canceled);

  client->async_cancel_goal(id, keep_cancel_answer());
  settle();
  ASSERT_TRUE(cancel_answer.has_value());
  EXPECT_EQ(cancel_answer->return_code(), static_cast<int8_t>(CancelReturnCode::GoalTerminated));
}

TEST_F(LockstepAction, CancelOfAnUnknownGoalAndRefusedCancel) {
  Server s(*node_, "wait");
  auto client = create_action_client<Wait>(*node_, "wait");
  client->async_cancel_goal(random_goal_id(), keep_cancel_answer());
  settle();
  ASSERT_TRUE(cancel_answer.has_value());
  EXPECT_EQ(cancel_answer->return_code(), static_cast<int8_t>(CancelReturnCode::UnknownGoalId));

  // Cancel of every goal when there is none: no error, nothing canceling (as rcl_action).
  client->async_cancel_all_goals(keep_cancel_answer());
  settle();
  ASSERT_TRUE(cancel_answer.has_value());
  EXPECT_EQ(cancel_answer->return_code(), 0);
  EXPECT_TRUE(cancel_answer->goals_canceling().empty());

  Seen seen;
  const GoalId id = client->async_send_goal(wait_goal(5), options_into(seen));
  settle();
  s.accept_cancel = false;
  client->async_cancel_goal(id, keep_cancel_answer());
  settle();
  ASSERT_TRUE(cancel_answer.has_value());
  EXPECT_EQ(cancel_answer->return_code(), static_cast<int8_t>(CancelReturnCode::Rejected));
  EXPECT_EQ(s.handles[0]->status(), GoalStatus::Executing);
}

TEST_F(LockstepAction, SeveralGoalsAndCancelAll) {
  Server s(*node_, "wait");
  auto client = create_action_client<Wait>(*node_, "wait");
  Seen a, b, c;
  const GoalId ida = client->async_send_goal(wait_goal(1), options_into(a));
  const GoalId idb = client->async_send_goal(wait_goal(2), options_into(b));
  settle();
  ctx_->time_source()->set_sim_time(Time::from_seconds(20.0));
  const GoalId idc = client->async_send_goal(wait_goal(3), options_into(c));
  settle();
  ASSERT_EQ(s.handles.size(), 3u);
  EXPECT_EQ(s.server->goal_count(), 3u);
  s.handles[1]->succeed(result_with(0));
  settle();
  ASSERT_TRUE(b.result.has_value());
  EXPECT_FALSE(a.result.has_value());

  // Those accepted at or before 15 s: goal a only (b has ended, c came later).
  client->async_cancel_goals_before(Time::from_seconds(15.0), keep_cancel_answer());
  settle();
  ASSERT_TRUE(cancel_answer.has_value());
  ASSERT_EQ(cancel_answer->goals_canceling().size(), 1u);
  EXPECT_EQ(cancel_answer->goals_canceling()[0].goal_id().uuid(), ida);

  client->async_cancel_all_goals(keep_cancel_answer());
  settle();
  ASSERT_TRUE(cancel_answer.has_value());
  ASSERT_EQ(cancel_answer->goals_canceling().size(), 1u);
  EXPECT_EQ(cancel_answer->goals_canceling()[0].goal_id().uuid(), idc);
  EXPECT_EQ(client->last_status(ida), GoalStatus::Canceling);
  EXPECT_EQ(client->last_status(idb), GoalStatus::Succeeded);
  EXPECT_EQ(client->last_status(idc), GoalStatus::Canceling);
}

TEST_F(LockstepAction, FinishedGoalsExpireAfterTheResultTimeout) {
  ActionServerOptions options;
  options.result_timeout = Duration::from_seconds(5.0);
  Server s(*node_, "wait", options);
  auto client = create_action_client<Wait>(*node_, "wait");
  Seen seen;
  const GoalId id = client->async_send_goal(wait_goal(1), options_into(seen));
  settle();
  s.handles[0]->succeed(result_with(0));
  settle();
  ctx_->time_source()->set_sim_time(Time::from_seconds(14.0));
  settle();
  EXPECT_EQ(s.server->status(id), GoalStatus::Succeeded);
  ctx_->time_source()->set_sim_time(Time::from_seconds(15.5));
  settle();
  EXPECT_EQ(s.server->status(id), GoalStatus::Unknown);
  EXPECT_EQ(s.server->goal_count(), 0u);
  EXPECT_EQ(s.server->goal_handle(id), nullptr);
}

TEST_F(LockstepAction, ResultOfAnExpiredGoalIsUnknown) {
  ActionServerOptions options;
  options.result_timeout = Duration{0};
  Server s(*node_, "wait", options);
  auto client = create_action_client<Wait>(*node_, "wait");
  Client::SendGoalOptions no_result;  // the result is not asked for until the goal expired
  const GoalId id = client->async_send_goal(wait_goal(1), no_result);
  settle();
  s.handles[0]->succeed(result_with(0));
  settle();
  EXPECT_EQ(s.server->status(id), GoalStatus::Unknown);
  // A second client asks for the result of the forgotten goal through the wire form.
  auto channel = std::make_shared<detail::ChannelClient>(*node_, "/wait/_action/get_result",
                                                         service_types<Wait::GetResultService>());
  channel->start();
  Wait::GetResultService::Request request;
  request.goal_id().uuid(id);
  std::optional<int8_t> status;
  channel->send(detail::serialize(request), [&status](const std::vector<uint8_t>& bytes) {
    Wait::GetResultService::Response r;
    ASSERT_TRUE(detail::deserialize(bytes, r));
    status = r.status();
  });
  settle();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, static_cast<int8_t>(GoalStatus::Unknown));
}

TEST_F(LockstepAction, TransitionsOutsideTheStateMachineThrowWithTheirNames) {
  Server s(*node_, "wait");
  auto client = create_action_client<Wait>(*node_, "wait");
  Seen seen;
  client->async_send_goal(wait_goal(1), options_into(seen));
  settle();
  s.handles[0]->succeed(result_with(0));
  try {
    s.handles[0]->abort(result_with(0));
    FAIL() << "abort after succeed must throw";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("SUCCEEDED"), std::string::npos) << what;
    EXPECT_NE(what.find("ABORTED"), std::string::npos) << what;
    EXPECT_NE(what.find("/wait"), std::string::npos) << what;
  }
  EXPECT_THROW(s.handles[0]->canceled(result_with(0)), Error);
}

TEST_F(LockstepAction, NoServerAndNoDdsIsAClearError) {
  auto client = create_action_client<Wait>(*node_, "nobody");
  EXPECT_FALSE(client->action_server_is_ready());
  try {
    client->async_send_goal(wait_goal(1), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nobody/_action/send_goal"), std::string::npos)
        << e.what();
  }
}

TEST(GoalIds, RandomIdsAreVersion4AndRoundTripAsText) {
  const GoalId a = random_goal_id();
  const GoalId b = random_goal_id();
  EXPECT_NE(a, b);
  EXPECT_EQ(a[6] >> 4, 4);
  EXPECT_EQ(a[8] & 0xc0, 0x80);
  EXPECT_EQ(goal_id_from_string(to_string(a)), a);
  EXPECT_EQ(to_string(a).size(), 36u);
  EXPECT_THROW(goal_id_from_string("1234"), Error);
  EXPECT_THROW(goal_id_from_string("zz" + std::string(30, '0')), Error);
  EXPECT_TRUE(is_zero(GoalId{}));
}

TEST(DdsAction, GoalFeedbackCancelAcrossParticipants) {
  testing::DomainLease domain;
  auto server_ctx = Context::create();
  auto client_ctx = Context::create();
  Node server_node(server_ctx, testing::node_options("server"));
  Node client_node(client_ctx, testing::node_options("client"));
  Server s(server_node, "/wait");
  testing::Spinner server_spin(*server_ctx);
  auto client = create_action_client<Wait>(client_node, "/wait");
  ASSERT_TRUE(client->wait_for_action_server(std::chrono::seconds(20)));

  std::mutex m;
  Seen seen;
  Client::SendGoalOptions o;
  o.goal_response = [&](const Client::GoalAnswer& a) {
    std::lock_guard<std::mutex> l(m);
    seen.answer = a;
  };
  o.feedback = [&](const GoalId&, const Wait::Feedback& f) {
    std::lock_guard<std::mutex> l(m);
    seen.feedback.push_back(f.time_left().sec());
  };
  o.result = [&](const Client::WrappedResult& r) {
    std::lock_guard<std::mutex> l(m);
    seen.result = r;
  };
  testing::Spinner client_spin(*client_ctx);
  const GoalId id = client->async_send_goal(wait_goal(5), o);
  auto locked = [&](auto f) {
    return [&m, f] {
      std::lock_guard<std::mutex> l(m);
      return f();
    };
  };
  ASSERT_TRUE(testing::wait_until(locked([&] { return seen.answer.has_value(); })));
  EXPECT_TRUE(seen.answer->accepted);
  std::shared_ptr<Handle> handle;
  ASSERT_TRUE(testing::wait_until([&] {
    handle = s.server->goal_handle(id);
    return handle != nullptr;
  }));
  Wait::Feedback f;
  f.time_left().sec(4);
  // The client's feedback reader may match a little after the goal: publish until it arrives.
  ASSERT_TRUE(testing::wait_until([&] {
    handle->publish_feedback(f);
    std::lock_guard<std::mutex> l(m);
    return !seen.feedback.empty();
  }));
  EXPECT_EQ(seen.feedback.front(), 4);

  std::optional<action_msgs::srv::CancelGoal_Response> answer;
  client->async_cancel_goal(id, [&](const action_msgs::srv::CancelGoal_Response& r) {
    std::lock_guard<std::mutex> l(m);
    answer = r;
  });
  ASSERT_TRUE(testing::wait_until(locked([&] { return answer.has_value(); })));
  EXPECT_EQ(answer->return_code(), 0);
  ASSERT_TRUE(testing::wait_until([&] { return handle->is_canceling(); }));
  handle->canceled(result_with(0));
  ASSERT_TRUE(testing::wait_until(locked([&] { return seen.result.has_value(); })));
  EXPECT_EQ(seen.result->status, GoalStatus::Canceled);
  ASSERT_TRUE(testing::wait_until([&] { return client->last_status(id) == GoalStatus::Canceled; }));
}

}  // namespace
}  // namespace veer
