// The line protocol between a launcher and the processes it starts: components
// (`tether component`, under `run` and `launch`) and the launchers of hosts (`tether launch`,
// under `deploy`). One message per line, flushed at once: a child writes on its stdout, the
// launcher on the child's stdin. Every side formats and parses through this header.
//
//   child -> launcher                        launcher -> child
//   UP             (launch) it runs and the    START <ns>  the common epoch: CLOCK_MONOTONIC to
//                  deployment is valid there               a component, CLOCK_REALTIME (the
//   SERVER_UP      (launch) its discovery                  one clock hosts share) to a launch
//                  server listens              STOP        stop now (so does stdin closing)
//   READY          every peer matched          MUTE <s>    (component) publish nothing for s
//   DIVERGED <t>   the loop left its bounds,               seconds, staying alive (soak faults)
//                  t seconds after the epoch
//   FAILED <what>  why it cannot go on
//   DONE [<dir>]   its files are written (a launch names its part of the run folder)
//
// A line that is not one of these parses as an error, never as a message: a runner's banner
// or a library's stray output on a child's stdout is told apart from the protocol.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace tether::launch::protocol {

enum class Word { kUp, kServerUp, kReady, kStart, kStop, kMute, kDiverged, kFailed, kDone };

struct Message {
  Word word = Word::kUp;
  std::int64_t epoch_ns = 0;  // START
  double seconds = 0.0;       // MUTE: for how long; DIVERGED: when, since the epoch
  std::string text;           // FAILED: what; DONE: the folder, or empty
};

// The words as they are written.
struct WordText {
  Word word;
  const char* text;
};
inline constexpr WordText kWords[] = {
    {Word::kUp, "UP"},
    {Word::kServerUp, "SERVER_UP"},
    {Word::kReady, "READY"},
    {Word::kStart, "START"},
    {Word::kStop, "STOP"},
    {Word::kMute, "MUTE"},
    {Word::kDiverged, "DIVERGED"},
    {Word::kFailed, "FAILED"},
    {Word::kDone, "DONE"},
};

inline const char* word_text(Word w) {
  for (const WordText& x : kWords) {
    if (x.word == w) return x.text;
  }
  return "?";
}

inline Message up() {
  return {Word::kUp, 0, 0.0, {}};
}
inline Message server_up() {
  return {Word::kServerUp, 0, 0.0, {}};
}
inline Message ready() {
  return {Word::kReady, 0, 0.0, {}};
}
inline Message start(std::int64_t epoch_ns) {
  return {Word::kStart, epoch_ns, 0.0, {}};
}
inline Message stop() {
  return {Word::kStop, 0, 0.0, {}};
}
inline Message mute(double s) {
  return {Word::kMute, 0, s, {}};
}
inline Message diverged(double t) {
  return {Word::kDiverged, 0, t, {}};
}
inline Message failed(std::string what) {
  return {Word::kFailed, 0, 0.0, std::move(what)};
}
// What a component says when its discovery did not complete within the bound.
inline constexpr const char* kDiscoveryIncomplete = "discovery";
inline Message done(std::string folder = {}) {
  return {Word::kDone, 0, 0.0, std::move(folder)};
}

// One line, without its newline. A text argument is kept on one line (line breaks become
// spaces) and a FAILED without one says so, so that what is formatted always parses.
inline std::string format(const Message& m) {
  std::string line = word_text(m.word);
  switch (m.word) {
    case Word::kStart:
      return line + " " + std::to_string(m.epoch_ns);
    case Word::kMute:
    case Word::kDiverged:
      return line + " " + std::to_string(m.seconds);
    case Word::kFailed:
    case Word::kDone: {
      std::string text = m.word == Word::kFailed && m.text.empty() ? "unknown failure" : m.text;
      for (char& c : text) c = c == '\n' || c == '\r' ? ' ' : c;
      return text.empty() ? line : line + " " + text;
    }
    default:
      return line;
  }
}

namespace detail {
inline bool whole_int(std::string_view s, std::int64_t& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}
inline bool whole_finite(std::string_view s, double& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}
inline std::optional<Message> fail(std::string* error, std::string why) {
  if (error) *error = std::move(why);
  return std::nullopt;
}
}  // namespace detail

// The message a line carries; nullopt (and why, in *error) when it is not one. A trailing
// carriage return is ignored (a runner on a terminal adds one).
inline std::optional<Message> parse(std::string_view line, std::string* error = nullptr) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const std::size_t space = line.find(' ');
  const std::string_view word = line.substr(0, space);
  const bool has_arg = space != std::string_view::npos;
  const std::string_view arg = has_arg ? line.substr(space + 1) : std::string_view();
  Message m;
  bool known = false;
  for (const WordText& x : kWords) {
    if (word == x.text) {
      m.word = x.word;
      known = true;
    }
  }
  const std::string quoted = "'" + std::string(line) + "'";
  if (!known) return detail::fail(error, quoted + ": not a protocol word");
  switch (m.word) {
    case Word::kStart:
      if (!detail::whole_int(arg, m.epoch_ns) || m.epoch_ns < 0)
        return detail::fail(error, quoted + ": START needs an epoch in ns (an integer >= 0)");
      return m;
    case Word::kMute:
      if (!detail::whole_finite(arg, m.seconds) || m.seconds <= 0.0)
        return detail::fail(error, quoted + ": MUTE needs a duration in s (a number > 0)");
      return m;
    case Word::kDiverged:
      if (!detail::whole_finite(arg, m.seconds))
        return detail::fail(error, quoted + ": DIVERGED needs a time in s (a finite number)");
      return m;
    case Word::kFailed:
      if (arg.empty()) return detail::fail(error, quoted + ": FAILED needs what failed");
      m.text = std::string(arg);
      return m;
    case Word::kDone:
      if (has_arg && arg.empty())
        return detail::fail(error, quoted + ": DONE with an empty folder");
      m.text = std::string(arg);
      return m;
    default:
      if (has_arg) return detail::fail(error, quoted + ": " + word_text(m.word) + " takes nothing");
      return m;
  }
}

}  // namespace tether::launch::protocol
