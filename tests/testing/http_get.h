// A GET over a plain TCP connection to a server on loopback, the path sent
// exactly as given (no client normalises "..": the tests of path traversal
// need that), for the tests of serve/ and metrics/.
//
//   HttpGetResult got = HttpGet(server->port(), "/files/../../etc/passwd");
//   EXPECT_EQ(got.status, 404);
#ifndef PONDER_TESTS_TESTING_HTTP_GET_H_
#define PONDER_TESTS_TESTING_HTTP_GET_H_

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace ponder::testing_http {

struct HttpGetResult {
  int status = 0;  // 0: no answer
  std::string headers;
  std::string body;
};

inline HttpGetResult HttpGet(int port, const std::string& path) {
  HttpGetResult result;
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return result;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) !=
      0) {
    close(fd);
    return result;
  }
  const std::string request = "GET " + path +
                              " HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                              "Connection: close\r\n\r\n";
  if (send(fd, request.data(), request.size(), 0) !=
      static_cast<ssize_t>(request.size())) {
    close(fd);
    return result;
  }
  std::string answer;
  char buffer[65536];
  for (ssize_t got; (got = recv(fd, buffer, sizeof(buffer), 0)) > 0;) {
    answer.append(buffer, static_cast<size_t>(got));
  }
  close(fd);
  const size_t end = answer.find("\r\n\r\n");
  if (answer.rfind("HTTP/1.1 ", 0) != 0 || end == std::string::npos) {
    return result;
  }
  result.status = std::atoi(answer.c_str() + 9);
  result.headers = answer.substr(0, end);
  result.body = answer.substr(end + 4);
  return result;
}

}  // namespace ponder::testing_http

#endif  // PONDER_TESTS_TESTING_HTTP_GET_H_
