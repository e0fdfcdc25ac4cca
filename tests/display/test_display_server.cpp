// The display's HTTP side without a browser: the page's files at their paths, the event
// stream, and hostile requests answered with a clear error while the server keeps serving.
#include <gtest/gtest.h>

#include <httplib.h>

#include <chrono>
#include <thread>

#include "adapters/display/display_server.hpp"
#include "raw_http.hpp"

namespace tma::display {
namespace {

using test::get_request;
using test::raw_status;

std::vector<WebAsset> test_assets() {
  return {{"/", "text/html; charset=utf-8", "<!doctype html><p>page</p>"},
          {"/display.js", "text/javascript; charset=utf-8", "// js"}};
}

class DisplayServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerSettings s;
    s.port = 0;  // any free port: tests run side by side
    s.max_streams = 2;
    s.keepalive_ms = 100;
    server = std::make_unique<DisplayServer>(s, test_assets(), hub);
    server->start();
  }
  int port() const { return server->port(); }
  /// The server still answers an ordinary request (after a hostile one).
  void expect_still_serving() { EXPECT_EQ(raw_status(port(), get_request("/")), 200); }

  EventHub hub;
  std::unique_ptr<DisplayServer> server;
};

TEST_F(DisplayServerTest, ServesThePageItsFilesAndSecurityHeaders) {
  httplib::Client c("127.0.0.1", port());
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->body, "<!doctype html><p>page</p>");
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(page->get_header_value("X-Content-Type-Options"), "nosniff");
  EXPECT_NE(page->get_header_value("Content-Security-Policy").find("default-src 'self'"), std::string::npos);
  auto js = c.Get("/display.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->status, 200);
  EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
}

TEST_F(DisplayServerTest, UnknownPathsAndTraversalAre404) {
  for (const char* target : {"/nothing", "/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/display.js/../../x",
                             "/..%2f..%2fetc%2fpasswd", "//etc/passwd", "/display.js%00.html", "/index.html"}) {
    EXPECT_EQ(raw_status(port(), get_request(target)), 404) << target;
  }
  expect_still_serving();
}

TEST_F(DisplayServerTest, OversizedRequestsGet4xxAndTheServerKeepsServing) {
  EXPECT_EQ(raw_status(port(), get_request("/" + std::string(9000, 'a'))), 414);  // URI over 8 KiB
  EXPECT_EQ(raw_status(port(), get_request("/", "X-Big: " + std::string(9000, 'b') + "\r\n")), 400);  // a header over 8 KiB
  std::string many;
  for (int i = 0; i < 100; ++i) many += "X-H" + std::to_string(i) + ": v\r\n";
  EXPECT_EQ(raw_status(port(), get_request("/", many)), 431);
  // Bodies: no method that carries one is served (405 before the body is read; httplib
  // reads none for GET), so the payload limit is only a second guard.
  const std::string body(4096, 'x');
  EXPECT_EQ(raw_status(port(), "POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 4096\r\nConnection: close\r\n\r\n" + body), 405);
  EXPECT_EQ(raw_status(port(), "GET / HTTP/1.1\r\nHost: x\r\nContent-Length: 4096\r\nConnection: close\r\n\r\n" + body), 200);
  EXPECT_EQ(raw_status(port(), "PUT /events HTTP/1.1\r\nHost: x\r\nContent-Length: 1\r\nConnection: close\r\n\r\nx"), 405);
  EXPECT_EQ(raw_status(port(), "NONSENSE\r\n\r\n"), 400);
  expect_still_serving();
}

TEST_F(DisplayServerTest, EventStreamSendsTheSceneTheBacklogThenEveryFrame) {
  hub.set_scene(R"({"type":"scene"})");
  hub.publish("frame", R"({"n":1})");
  std::string got;
  httplib::Client c("127.0.0.1", port());
  std::thread later([this] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    hub.publish("frame", R"({"n":2})");
  });
  auto res = c.Get("/events", [&](const char* data, std::size_t n) {
    got.append(data, n);
    return got.find(R"({"n":2})") == std::string::npos;  // stop reading after the second frame
  });
  later.join();
  EXPECT_NE(got.find("event: scene\ndata: {\"type\":\"scene\"}\n\n"), std::string::npos) << got;
  // Published before the browser came: backlog, which the page does not count as drawn.
  const auto first = got.find("event: backlog\ndata: {\"n\":1}\n\n");
  const auto second = got.find("event: frame\ndata: {\"n\":2}\n\n");
  EXPECT_NE(first, std::string::npos) << got;
  EXPECT_NE(second, std::string::npos) << got;
  EXPECT_LT(got.find("event: scene"), first);
  EXPECT_LT(first, second);
}

TEST_F(DisplayServerTest, StreamsBeyondTheLimitGet503AndClosedOnesAreFreed) {
  // Two streams held open (the limit), a third refused, then the two closed: room again.
  auto hold = [this](std::atomic<bool>& stop) {
    httplib::Client c("127.0.0.1", port());
    c.Get("/events", [&](const char*, std::size_t) { return !stop.load(); });
  };
  std::atomic<bool> stop{false};
  std::thread a(hold, std::ref(stop)), b(hold, std::ref(stop));
  for (int i = 0; i < 100 && server->open_streams() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(server->open_streams(), 2);
  EXPECT_EQ(raw_status(port(), get_request("/events")), 503);
  expect_still_serving();
  stop = true;
  a.join();
  b.join();
  for (int i = 0; i < 100 && server->open_streams() > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(server->open_streams(), 0);
}

TEST(ParseListen, AcceptsAddrPortAndNamesTheFormOtherwise) {
  ServerSettings s;
  parse_listen("0.0.0.0:9000", s);
  EXPECT_EQ(s.host, "0.0.0.0");
  EXPECT_EQ(s.port, 9000);
  for (const char* bad : {"8090", ":8090", "localhost:", "localhost:http", "localhost:70000", "h:123456"}) {
    try {
      parse_listen(bad, s);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("ADDR:PORT"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tma::display
