#include "util/Params.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

hbf::ParamSet sample() {
    hbf::ParamSet p;
    p.declare({"ik.restarts", hbf::ParamType::Integer, "restarts", 1, 100, 12,
               "IK restarts per pose"});
    p.declare({"motion.step", hbf::ParamType::Real, "rad", 0.01, 1.0, 0.3, "joint step"});
    p.declare({"search.macros", hbf::ParamType::Boolean, "", 0, 1, 1, "macro actions"});
    return p;
}

TEST(ParamsTest, DeclaredDefaultsAreTheValues) {
    const hbf::ParamSet p = sample();
    EXPECT_EQ(p.integer("ik.restarts"), 12);
    EXPECT_DOUBLE_EQ(p.real("motion.step"), 0.3);
    EXPECT_TRUE(p.flag("search.macros"));
    EXPECT_TRUE(p.changed().empty());
    ASSERT_EQ(p.specs().size(), 3u);
    EXPECT_EQ(p.specs()[1].name, "motion.step");  // declaration order
}

TEST(ParamsTest, SetChecksTypeAndRange) {
    hbf::ParamSet p = sample();
    EXPECT_FALSE(p.set("ik.restarts", "8"));
    EXPECT_EQ(p.integer("ik.restarts"), 8);
    const auto frac = p.set("ik.restarts", "0.5");
    ASSERT_TRUE(frac);
    EXPECT_EQ(*frac,
              "parameter 'ik.restarts' must be an integer in [1, 100] (restarts), got '0.5'");
    EXPECT_TRUE(p.set("motion.step", "2"));     // out of range
    EXPECT_TRUE(p.set("motion.step", "abc"));   // not a number
    EXPECT_TRUE(p.set("motion.step", "0.1x"));  // trailing garbage
    EXPECT_TRUE(p.set("motion.step", "nan"));
    EXPECT_DOUBLE_EQ(p.real("motion.step"), 0.3);  // a refused value changes nothing
    EXPECT_FALSE(p.set("search.macros", "false"));
    EXPECT_FALSE(p.flag("search.macros"));
    EXPECT_TRUE(p.set("search.macros", "maybe"));
    ASSERT_EQ(p.changed().size(), 2u);
    EXPECT_EQ(p.changed()[0].first, "ik.restarts");
    p.reset();
    EXPECT_TRUE(p.changed().empty());
}

TEST(ParamsTest, UnknownNameSuggestsTheClosest) {
    hbf::ParamSet p = sample();
    const auto e = p.set("ik.restart", "3");
    ASSERT_TRUE(e);
    EXPECT_EQ(*e, "unknown parameter 'ik.restart' (did you mean 'ik.restarts'?)");
    const auto far = p.set("completely.different", "3");
    ASSERT_TRUE(far);
    EXPECT_EQ(*far, "unknown parameter 'completely.different'");
}

TEST(ParamsTest, AssignParsesNameEqualsValue) {
    hbf::ParamSet p = sample();
    EXPECT_FALSE(p.assign("motion.step=0.05"));
    EXPECT_DOUBLE_EQ(p.real("motion.step"), 0.05);
    EXPECT_TRUE(p.assign("motion.step"));
    EXPECT_TRUE(p.assign("=3"));
}

TEST(ParamsTest, BadDeclarationsAreProgrammingErrors) {
    hbf::ParamSet p = sample();
    EXPECT_THROW(p.declare({"ik.restarts", hbf::ParamType::Integer, "", 1, 2, 1, ""}),
                 std::logic_error);
    EXPECT_THROW(p.declare({"x", hbf::ParamType::Real, "", 1, 2, 3, ""}), std::logic_error);
    EXPECT_THROW(p.declare({"y", hbf::ParamType::Integer, "", 0.5, 2, 1, ""}), std::logic_error);
    EXPECT_THROW(p.declare({"", hbf::ParamType::Real, "", 0, 1, 0, ""}), std::logic_error);
    EXPECT_THROW((void)p.real("nope"), std::out_of_range);
    EXPECT_THROW((void)p.real("ik.restarts"), std::logic_error);  // declared as an integer
}

TEST(ParamsTest, ListingHasEveryParameterWithUnitRangeAndDefault) {
    hbf::ParamSet p = sample();
    std::string text = hbf::listParams(p);
    EXPECT_NE(text.find("ik.restarts"), std::string::npos);
    EXPECT_NE(text.find("[0.01, 1]"), std::string::npos);
    EXPECT_NE(text.find("true|false"), std::string::npos);
    EXPECT_EQ(text.find("value"), std::string::npos);  // nothing changed: no value column
    ASSERT_FALSE(p.set("ik.restarts", "5"));
    text = hbf::listParams(p);
    EXPECT_NE(text.find("value"), std::string::npos);
    EXPECT_EQ(text.back(), '\n');
}

}  // namespace
