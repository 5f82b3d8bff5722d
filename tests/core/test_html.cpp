#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "andi/core/html.hpp"

using andi::html_escape;
using andi::relative_file_references;

// [utest->dsn~report-html~1]
TEST_CASE("dsn~report-html: html_escape replaces the five characters that change HTML, and nothing else",
          "[core][html]") {
  CHECK(html_escape("a < b && c > \"d\" 'e'") == "a &lt; b &amp;&amp; c &gt; &quot;d&quot; &#39;e&#39;");
  CHECK(html_escape("<script>alert(1)</script>") == "&lt;script&gt;alert(1)&lt;/script&gt;");
  CHECK(html_escape("deg/s, rad/s^2, |x - y| <= 1e-7") == "deg/s, rad/s^2, |x - y| &lt;= 1e-7");
  CHECK(html_escape("").empty());
}

// [utest->dsn~report-html~1]
TEST_CASE("dsn~report-html: relative_file_references lists the relative href and src files once, in order",
          "[core][html]") {
  const std::string page =
      "<a href=\"#trace\">x</a> <a href=\"trace/trace-matrix.md\">m</a>\n"
      "<img src=\"figures/fig9.png\" alt=\"f\"> <a href=\"https://example.org/a\">e</a>\n"
      "<img src=\"data:image/png;base64,AAAA\"> <a href=\"/etc/passwd\">abs</a> <a href=\"//host/x\">net</a>\n"
      "<a href=\"figures/fig9.png\">again</a> <a href=\"golden/a&amp;b.txt\">escaped</a>\n"
      "<a href=\"claims/claims.md#sim1\">fragment</a> <a href=\"dir:x/y.md\">colon-file</a>\n"
      "<p data-src=\"not/an/attribute.png\">" +
      html_escape("escaped text src=\"not/a/reference\"") + "</p>";
  CHECK(relative_file_references(page) ==
        std::vector<std::string>{"trace/trace-matrix.md", "figures/fig9.png", "golden/a&b.txt", "claims/claims.md"});
  CHECK(relative_file_references("<p>no links</p>").empty());
}

// [utest->dsn~report-html~1]
TEST_CASE("dsn~report-html: a reference in text that html_escape wrote is found as written", "[core][html]") {
  const std::string name = "golden/case \"quoted\" <1>.txt";
  const std::string page = "<a href=\"" + html_escape(name) + "\">" + html_escape(name) + "</a>";
  CHECK(relative_file_references(page) == std::vector<std::string>{name});
}
