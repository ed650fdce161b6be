// The .inp dialects (inp_dialect.h): names round-trip, anything else is a usage error.
#include "vdbmesh/util/errors.h"
#include "vdbmesh/write/inp_dialect.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(InpDialect, NamesRoundTripAndOthersAreRefused)
{
    for (InpDialect d : {InpDialect::ABAQUS, InpDialect::CALCULIX})
        EXPECT_EQ(parseInpDialect(inpDialectName(d)), d);
    EXPECT_STREQ(inpDialectName(InpDialect::CALCULIX), "calculix");
    EXPECT_THROW(parseInpDialect("Abaqus"), UsageError);
    EXPECT_THROW(parseInpDialect(""), UsageError);
}

}  // namespace
}  // namespace vdbmesh::test
