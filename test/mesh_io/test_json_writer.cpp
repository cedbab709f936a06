// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Json_writer: exact expected documents (commas, nesting, indentation, escaping, null for
// non-finite numbers), misuse rejected, atomic text files.

#include "test_mesh_io_helpers.h"

#include <CGAL_Lens4D/IO/json_writer.h>

#include <cstdint>
#include <limits>

using namespace lens4d_mesh_io_test;

BOOST_AUTO_TEST_SUITE(json_writer)

BOOST_AUTO_TEST_CASE(nested_document_pretty_printed) {
  Json_writer w;
  w.begin_object();
  w.key("name").value("lens");
  w.key("cells").value(std::size_t(1572864));
  w.key("radius").value(0.25);
  w.key("ok").value(true);
  w.key("list").begin_array().value(1).value(-2).begin_object().key("a").value(false).end_object();
  w.begin_array().end_array().end_array();
  w.key("empty").begin_object().end_object();
  w.key("nested").begin_object().key("deep").begin_array().value("x").end_array().end_object();
  w.key("nothing").null_value();
  w.end_object();
  const std::string expected = "{\n"
                               "  \"name\": \"lens\",\n"
                               "  \"cells\": 1572864,\n"
                               "  \"radius\": 0.25,\n"
                               "  \"ok\": true,\n"
                               "  \"list\": [\n"
                               "    1,\n"
                               "    -2,\n"
                               "    {\n"
                               "      \"a\": false\n"
                               "    },\n"
                               "    []\n"
                               "  ],\n"
                               "  \"empty\": {},\n"
                               "  \"nested\": {\n"
                               "    \"deep\": [\n"
                               "      \"x\"\n"
                               "    ]\n"
                               "  },\n"
                               "  \"nothing\": null\n"
                               "}";
  BOOST_TEST(w.is_complete());
  BOOST_TEST(w.str() == expected);
}

BOOST_AUTO_TEST_CASE(compact_output_and_top_level_scalars) {
  Json_writer w(0);
  w.begin_array().value(1).begin_object().key("k").value("v").key("e").begin_array().end_array();
  w.end_object().end_array();
  BOOST_TEST(w.str() == "[1,{\"k\":\"v\",\"e\":[]}]");

  Json_writer s;
  s.value(std::string("only"));
  BOOST_TEST(s.str() == "\"only\"");
  Json_writer e;
  e.begin_array().end_array();
  BOOST_TEST(e.str() == "[]");
}

BOOST_AUTO_TEST_CASE(strings_are_escaped) {
  Json_writer w(0);
  const std::string nasty = std::string("q\"b\\s/n\nt\tr\rb\bf\f") + '\x01' + '\x1f' + '\0' +
                            "\x7f" + "\xc3\xa9"; // DEL and UTF-8 'e acute' pass through
  w.begin_object().key("k\"ey\n").value(nasty).end_object();
  BOOST_TEST(w.str() == "{\"k\\\"ey\\n\":\"q\\\"b\\\\s/n\\nt\\tr\\rb\\bf\\f\\u0001\\u001f\\u0000"
                        "\x7f\xc3\xa9\"}");
  BOOST_TEST(Json_writer::escape("a\"b") == "a\\\"b");
}

BOOST_AUTO_TEST_CASE(numbers_exact_and_non_finite_as_null) {
  Json_writer w(0);
  w.begin_array();
  w.value(std::numeric_limits<double>::quiet_NaN());
  w.value(std::numeric_limits<double>::infinity());
  w.value(-std::numeric_limits<double>::infinity());
  w.value(0.1).value(1e300).value(-0.0).value(2.0).value(1.0 / 3.0).value(1.5f);
  w.value(std::numeric_limits<int>::min());
  w.value(std::numeric_limits<std::size_t>::max());
  w.value(std::int64_t(-5)).value(std::uint8_t(200)).value(false);
  w.end_array();
  BOOST_TEST(w.str() == "[null,null,null,0.1,1e+300,-0,2,0.3333333333333333,1.5,-2147483648,"
                        "18446744073709551615,-5,200,false]");
}

BOOST_AUTO_TEST_CASE(misuse_is_rejected_and_leaves_the_writer_unchanged) {
  const Error_code bad = Error_code::INVALID_PARAMETER;
  {
    Json_writer w;
    w.begin_object();
    BOOST_CHECK_EXCEPTION(w.value(1), Error, Has_code(bad, "without key"));
    BOOST_CHECK_EXCEPTION(w.end_array(), Error, Has_code(bad, "closing an object"));
    BOOST_CHECK_EXCEPTION(w.str(), Error, Has_code(bad, "unclosed"));
    w.key("a");
    BOOST_CHECK_EXCEPTION(w.key("b"), Error, Has_code(bad, "without value"));
    BOOST_CHECK_EXCEPTION(w.end_object(), Error, Has_code(bad, "without value"));
    w.value(1).end_object();
    BOOST_TEST(w.str() == "{\n  \"a\": 1\n}");
    BOOST_CHECK_EXCEPTION(w.value(2), Error, Has_code(bad, "complete top-level value"));
    BOOST_CHECK_EXCEPTION(w.end_object(), Error, Has_code(bad, "without an open container"));
    BOOST_TEST(w.str() == "{\n  \"a\": 1\n}");
  }
  {
    Json_writer w;
    w.begin_array();
    BOOST_CHECK_EXCEPTION(w.key("k"), Error, Has_code(bad, "outside an object"));
    BOOST_CHECK_EXCEPTION(w.end_object(), Error, Has_code(bad, "closing an array"));
    BOOST_CHECK_EXCEPTION(w.value(static_cast<const char*>(nullptr)), Error, Has_code(bad, "null"));
    w.end_array();
    BOOST_TEST(w.str() == "[]");
  }
  BOOST_CHECK_EXCEPTION(Json_writer().str(), Error, Has_code(bad, "before any value"));
  BOOST_CHECK_EXCEPTION(Json_writer(-1), Error, Has_code(bad, "negative"));
}

BOOST_AUTO_TEST_CASE(text_files_are_written_atomically) {
  const std::string dir = scratch_dir("json_text_file");
  Json_writer w;
  w.begin_object().key("x").value(1).end_object();
  write_text_file_atomically(dir + "/r.json", w.str() + "\n");
  BOOST_TEST(read_text(dir + "/r.json") == "{\n  \"x\": 1\n}\n");
  write_text_file_atomically(dir + "/r.json", "");
  BOOST_TEST(read_text(dir + "/r.json").empty());
  BOOST_TEST(entries(dir) == std::vector<std::string>{"r.json"});
  const std::string missing = dir + "/none/r.json";
  BOOST_CHECK_EXCEPTION(write_text_file_atomically(missing, "x"), Error,
                        Has_code(Error_code::IO_ERROR, missing));
  BOOST_TEST(entries(dir) == std::vector<std::string>{"r.json"});
}

BOOST_AUTO_TEST_SUITE_END()
