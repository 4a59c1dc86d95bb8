#include <gtest/gtest.h>

TEST(QpPlaceholder, X){}
