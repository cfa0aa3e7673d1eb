// Tests of src/core/result_columns.cpp: the header lines are those man/obc.1 documents.
#include <catch2/catch.hpp>
#include <string>

#include "obc/result_columns.hpp"

using namespace obc;

TEST_CASE("the result files' header lines", "[result_columns]") {
    CHECK(columns::jointsHeader() ==
          "time,LShoulderPitch,LShoulderRoll,LElbowYaw,LElbowRoll,RShoulderPitch,RShoulderRoll,RElbowYaw,RElbowRoll\n");
    CHECK(columns::weightsHeader(2) == "window,start,end,samples,partial,joint,alpha_1,alpha_2,cost,rms_error,condition,rank,status\n");
    CHECK(columns::weightsHeader(0) == "window,start,end,samples,partial,joint,cost,rms_error,condition,rank,status\n");
    CHECK(columns::limbErrorHeader() == "time,floor_deg,composed_deg,regulated_deg,command_deg\n");
    CHECK(columns::limbErrorHeaderSafe() == "time,floor_deg,composed_deg,regulated_deg,persample_deg,command_deg\n");
    const std::string t = columns::trajectoryHeader();
    CHECK(t.rfind("time,LShoulderPitch_human,LShoulderPitch_composed,LShoulderPitch_regulated,LShoulderPitch_persample,"
                  "LShoulderRoll_human,",
                  0) == 0);
    CHECK(t.find("RElbowRoll_regulated,RElbowRoll_persample,LShoulderPitch_played,LShoulderRoll_played,") !=
          std::string::npos);
    CHECK(t.size() > 40);
    CHECK(t.substr(t.size() - 35) == "RElbowYaw_played,RElbowRoll_played\n");
    std::size_t commas = 0;
    for (char c : t) commas += c == ',';
    CHECK(commas == 40);  // time, 8 joints x 4 curves, then 8 x J_played
    CHECK(columns::played(7) == "RElbowRoll_played");
    CHECK(columns::trajectory(7, 0) == "RElbowRoll_human");
    CHECK(columns::alpha(16) == "alpha_16");
}
