#include <catch2/catch.hpp>

#include <cmath>

#include "json_writer.hpp"

TEST_CASE("the JSON writer nests, escapes and writes null for non-finite numbers", "[app][json]") {
  evtol::app::JsonWriter j;
  j.begin_object();
  j.key("a").value(1.5).key("s").value("q\"\\\n");
  j.key("list").array({1.0, NAN});
  j.key("o").begin_object().key("t").value(true).key("n").null().end_object();
  j.key("e").begin_array().end_array();
  j.end_object();
  CHECK(j.str() ==
        "{\n  \"a\": 1.5,\n  \"s\": \"q\\\"\\\\\\n\",\n  \"list\": [1, null],\n  \"o\": {\n    \"t\": true,\n    \"n\": "
        "null\n  },\n  \"e\": []\n}\n");
}

TEST_CASE("an unclosed document is an error", "[app][json]") {
  evtol::app::JsonWriter j;
  j.begin_object();
  CHECK_THROWS_AS(j.str(), std::logic_error);
}
