// The held-fraction bins of fidelity.md, counted by hand.
#include <gtest/gtest.h>

#include <stdexcept>

#include "report/held_bins.h"

namespace graspsim {
namespace {

TEST(HeldBinsTest, CountsEachValueInItsBin) {
  // Edges 0, 1, 2: [0, 1) gets 0.0 (held), 0.5 (dropped) and -1 (below the first edge: the first
  // bin); [1, 2] gets 1.0 (held), 2.0 (the last edge belongs to the last bin, held) and 7 (above it).
  const std::vector<std::pair<double, bool>> values = {{0.0, true}, {0.5, false}, {-1.0, false},
                                                       {1.0, true}, {2.0, true},  {7.0, false}};
  const std::vector<HeldBin> bins = BinHeld(values, {0.0, 1.0, 2.0});
  ASSERT_EQ(bins.size(), 2u);
  EXPECT_EQ(bins[0].candidates, 3);
  EXPECT_EQ(bins[0].held, 1);
  EXPECT_EQ(bins[1].candidates, 3);
  EXPECT_EQ(bins[1].held, 2);
  EXPECT_DOUBLE_EQ(bins[1].Fraction(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(bins[0].lo, 0.0);
  EXPECT_DOUBLE_EQ(bins[1].hi, 2.0);
}

TEST(HeldBinsTest, TableAndChartShowEveryBin) {
  const std::vector<HeldBin> bins = BinHeld({{0.2, true}, {0.7, false}}, {0.0, 0.5, 1.0});
  const std::string md = HeldBinsMarkdown("margin", bins);
  EXPECT_NE(md.find("| [0, 0.5) | 1 | 1 | 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| [0.5, 1] | 1 | 0 | 0.00 |"), std::string::npos) << md;
  const std::string html = HeldBinsHtml("+weight", "margin", bins);
  EXPECT_EQ(html.find("<svg"), std::string::npos);
  // The chart's figures (the canvas's JSON, HTML-escaped): each bin's label, fraction and count.
  EXPECT_NE(html.find("<canvas class=\"graspsim-chart\""), std::string::npos) << html;
  EXPECT_NE(html.find("&quot;labels&quot;:[&quot;[0, 0.5)&quot;,&quot;[0.5, 1]&quot;]"), std::string::npos) << html;
  EXPECT_NE(html.find("&quot;values&quot;:[1.0,0.0]"), std::string::npos) << html;
  EXPECT_NE(html.find("&quot;notes&quot;:[&quot;1/1 held&quot;,&quot;0/1 held&quot;]"), std::string::npos) << html;
  // The table beneath it, for a page without scripts.
  EXPECT_NE(html.find("<tr><td>[0, 0.5)</td><td>1</td><td>1</td><td>1.00</td></tr>"), std::string::npos) << html;
  EXPECT_NE(html.find("<tr><td>[0.5, 1]</td><td>1</td><td>0</td><td>0.00</td></tr>"), std::string::npos) << html;
}

TEST(HeldBinsTest, EdgesMustIncrease) {
  EXPECT_THROW(BinHeld({}, {1.0}), std::logic_error);
  EXPECT_THROW(BinHeld({}, {1.0, 1.0}), std::logic_error);
  EXPECT_THROW(BinHeld({}, {2.0, 1.0}), std::logic_error);
}

}  // namespace
}  // namespace graspsim
