#include <gtest/gtest.h>

#include <linux/can/error.h>

#include <string>

#include "can_io/can_error.hpp"

namespace ulc::can_io {
namespace {

CanFrame error_frame(std::uint32_t classes, std::array<std::uint8_t, 8> data = {}) {
  CanFrame f;
  f.error = true;
  f.id = classes;
  f.len = 8;
  f.data = data;
  return f;
}

std::string text(const CanErrorReport& r) {
  char buf[256];
  const std::size_t n = format_error_report(r, buf, sizeof buf);
  EXPECT_EQ(n, std::string(buf).size());
  return buf;
}

TEST(CanError, DecodesEveryField) {
  const CanErrorReport r =
      decode_error_frame(error_frame(CAN_ERR_LOSTARB | CAN_ERR_CRTL | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_CNT,
                                     {5, CAN_ERR_CRTL_RX_PASSIVE, CAN_ERR_PROT_STUFF, CAN_ERR_PROT_LOC_DATA,
                                      CAN_ERR_TRX_CANH_NO_WIRE, 0, 12, 130}));
  EXPECT_EQ(r.classes, CAN_ERR_LOSTARB | CAN_ERR_CRTL | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_CNT);
  EXPECT_EQ(r.arbitration_bit, 5);
  EXPECT_EQ(r.controller, CAN_ERR_CRTL_RX_PASSIVE);
  EXPECT_EQ(r.protocol_type, CAN_ERR_PROT_STUFF);
  EXPECT_EQ(r.protocol_location, CAN_ERR_PROT_LOC_DATA);
  EXPECT_EQ(r.transceiver, CAN_ERR_TRX_CANH_NO_WIRE);
  EXPECT_EQ(r.tx_error_count, 12);
  EXPECT_EQ(r.rx_error_count, 130);
}

TEST(CanError, StateFollowsWarningPassiveBusOffAndRestart) {
  BusErrors e;
  EXPECT_EQ(e.state, BusState::error_active);
  e.record(decode_error_frame(error_frame(CAN_ERR_CRTL, {0, CAN_ERR_CRTL_TX_WARNING})));
  EXPECT_EQ(e.state, BusState::error_warning);
  e.record(decode_error_frame(error_frame(CAN_ERR_CRTL, {0, CAN_ERR_CRTL_TX_PASSIVE})));
  EXPECT_EQ(e.state, BusState::error_passive);
  e.record(decode_error_frame(error_frame(CAN_ERR_LOSTARB, {3})));  // no state information
  EXPECT_EQ(e.state, BusState::error_passive);
  e.record(decode_error_frame(error_frame(CAN_ERR_BUSOFF)));
  EXPECT_EQ(e.state, BusState::bus_off);
  e.record(decode_error_frame(error_frame(CAN_ERR_RESTARTED)));
  EXPECT_EQ(e.state, BusState::error_active);
  e.record(decode_error_frame(error_frame(CAN_ERR_CRTL, {0, CAN_ERR_CRTL_RX_WARNING})));
  e.record(decode_error_frame(error_frame(CAN_ERR_CRTL, {0, CAN_ERR_CRTL_ACTIVE})));
  EXPECT_EQ(e.state, BusState::error_active);
  EXPECT_EQ(e.frames, 7u);
  EXPECT_EQ(e.controller, 4u);
  EXPECT_EQ(e.lost_arbitration, 1u);
  EXPECT_EQ(e.bus_off, 1u);
  EXPECT_EQ(e.restarted, 1u);
  EXPECT_EQ(e.last.controller, CAN_ERR_CRTL_ACTIVE);
}

TEST(CanError, BusOffWinsOverPassiveInTheSameFrame) {
  BusErrors e;
  e.record(decode_error_frame(error_frame(CAN_ERR_BUSOFF | CAN_ERR_CRTL, {0, CAN_ERR_CRTL_TX_PASSIVE})));
  EXPECT_EQ(e.state, BusState::bus_off);
}

TEST(CanError, CountsEachClassAndControllerOverflows) {
  BusErrors e;
  e.record(decode_error_frame(error_frame(CAN_ERR_TX_TIMEOUT | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_ACK |
                                              CAN_ERR_BUSERROR | CAN_ERR_CRTL,
                                          {0, CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW})));
  EXPECT_EQ(e.tx_timeout, 1u);
  EXPECT_EQ(e.protocol, 1u);
  EXPECT_EQ(e.transceiver, 1u);
  EXPECT_EQ(e.no_ack, 1u);
  EXPECT_EQ(e.bus_error, 1u);
  EXPECT_EQ(e.rx_overflow, 1u);
  EXPECT_EQ(e.tx_overflow, 1u);
  EXPECT_EQ(e.state, BusState::error_active);
}

TEST(CanError, DescribesClassesInWords) {
  EXPECT_EQ(text(decode_error_frame(error_frame(CAN_ERR_BUSOFF))), "bus off");
  EXPECT_EQ(text(decode_error_frame(error_frame(CAN_ERR_CRTL | CAN_ERR_CNT,
                                                {0, CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_WARNING, 0, 0, 0,
                                                 0, 97, 128}))),
            "controller problem (tx-error-warning,rx-error-passive), error counters tx 97 rx 128");
  EXPECT_EQ(text(decode_error_frame(error_frame(CAN_ERR_LOSTARB, {7}))), "lost arbitration at bit 7");
  EXPECT_EQ(text(decode_error_frame(error_frame(CAN_ERR_PROT | CAN_ERR_ACK,
                                                {0, 0, CAN_ERR_PROT_FORM | CAN_ERR_PROT_TX, CAN_ERR_PROT_LOC_ACK}))),
            "protocol violation (frame-format,on-transmission, location 0x19), no ACK on transmission");
  EXPECT_EQ(text(decode_error_frame(error_frame(0))), "unspecified error");
  EXPECT_STREQ(describe(BusState::error_passive), "error passive");
}

TEST(CanError, DescriptionIsTruncatedToTheBuffer) {
  char buf[8];
  const std::size_t n = format_error_report(decode_error_frame(error_frame(CAN_ERR_ACK)), buf, sizeof buf);
  EXPECT_EQ(n, 7u);
  EXPECT_STREQ(buf, "no ACK ");
}

}  // namespace
}  // namespace ulc::can_io
