// SPDX-License-Identifier: MIT
#include "common/error.hpp"
#include "common/handover.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <future>
#include <thread>
#include <vector>

using davn::Handover;
using namespace std::chrono_literals;

TEST_CASE("a hand-over gives the items in order, holding at most its capacity", "[common][handover]") {
    Handover<int> h(3);
    std::vector<int> got;
    std::thread user([&] {
        while (const auto v = h.pop()) got.push_back(*v);
    });
    for (int i = 0; i < 1000; ++i) CHECK(h.push(i));
    h.close();
    user.join();
    REQUIRE(got.size() == 1000);
    for (int i = 0; i < 1000; ++i) CHECK(got[static_cast<std::size_t>(i)] == i);

    Handover<int> bounded(2);
    CHECK(bounded.push(1));
    CHECK(bounded.push(2));
    auto third = std::async(std::launch::async, [&] { return bounded.push(3); });
    CHECK(third.wait_for(200ms) == std::future_status::timeout);  // full: the maker waits
    CHECK(bounded.pop() == 1);
    REQUIRE(third.wait_for(10s) == std::future_status::ready);
    CHECK(third.get());
    CHECK(bounded.try_pop() == 2);
    CHECK(bounded.try_pop() == 3);
    CHECK_FALSE(bounded.try_pop().has_value());  // empty and open: nothing now
}

TEST_CASE("a failure reaches the other side after the items before it", "[common][handover][errors]") {
    Handover<int> h(4);
    h.push(7);
    h.fail(std::make_exception_ptr(davn::Error("the writer failed")));
    CHECK_THROWS_WITH(h.push(8), "the writer failed");
    CHECK(h.pop() == 7);
    CHECK_THROWS_WITH(h.pop(), "the writer failed");
    CHECK_THROWS_WITH(h.try_pop(), "the writer failed");

    Handover<int> closed(4);
    closed.push(1);
    closed.close();
    closed.fail(std::make_exception_ptr(davn::Error("too late")));  // the end came already
    CHECK(closed.pop() == 1);
    CHECK_FALSE(closed.pop().has_value());

    // A user waiting for an item learns of the failure.
    Handover<int> waiting(1);
    auto popped = std::async(std::launch::async, [&] { return waiting.pop(); });
    CHECK(popped.wait_for(200ms) == std::future_status::timeout);
    waiting.fail(std::make_exception_ptr(davn::Error("gone")));
    REQUIRE(popped.wait_for(10s) == std::future_status::ready);
    CHECK_THROWS_WITH(popped.get(), "gone");
}

TEST_CASE("a stopped hand-over holds no one", "[common][handover]") {
    Handover<int> h(1);
    CHECK(h.push(1));
    auto pushed = std::async(std::launch::async, [&] { return h.push(2); });
    CHECK(pushed.wait_for(200ms) == std::future_status::timeout);
    h.stop();
    REQUIRE(pushed.wait_for(10s) == std::future_status::ready);
    CHECK_FALSE(pushed.get());        // dropped
    CHECK_FALSE(h.pop().has_value());  // nothing, at once
    CHECK_FALSE(h.push(3));
}
