#include "Firmware.h"

#include "Version.h"

namespace turmell {
namespace firmware {

using namespace protocol;

namespace {

int16_t saturatingSubtract(int16_t value, int16_t bias) {
  const int32_t v = static_cast<int32_t>(value) - bias;
  if (v > 32767) return 32767;
  if (v < -32768) return -32768;
  return static_cast<int16_t>(v);
}

}  // namespace

Firmware::Firmware(Board& board)
    : m_board(board), m_imu{Mpu6050(kImuBaseAddress), Mpu6050(kImuPlatformAddress)} {
  memset(&m_command, 0, sizeof m_command);
  memset(&m_calibration, 0, sizeof m_calibration);
}

void Firmware::begin() {
  const uint16_t lo = m_board.eepromRead(kEepromBootCounterAddress);
  const uint16_t hi = m_board.eepromRead(kEepromBootCounterAddress + 1);
  m_bootId = static_cast<uint16_t>((lo | (hi << 8)) + 1u);
  m_board.eepromWrite(kEepromBootCounterAddress, static_cast<uint8_t>(m_bootId & 0xFF));
  m_board.eepromWrite(kEepromBootCounterAddress + 1, static_cast<uint8_t>(m_bootId >> 8));

  loadCalibration();
  for (uint8_t i = 0; i < kImuCount; ++i) m_imu[i].begin(m_board);

  m_rate_hz = kDefaultRate_hz;
  m_alpha_q8 = kDefaultAlphaQ8;
  m_board.setSampleRate(m_rate_hz);
  m_streaming = true;

  const uint8_t flush = kDelimiter;
  if (m_board.txFree() > 0) m_board.txWrite(&flush, 1);
  sendIdentify(0);
  sendStatus();
  m_lastStatus_ms = m_board.millis();
}

void Firmware::onSampleTicks(uint16_t ticks, uint32_t tickTime_us) {
  if (ticks == 0) return;
  if (!m_streaming) return;
  m_droppedSamples += ticks - 1u;

  SamplePayload s;
  s.deviceTime_us = tickTime_us;
  s.flags = 0;
  for (uint8_t c = 0; c < kChannelCount; ++c) {
    const uint16_t raw = m_board.readAdc(c);
    s.raw_counts[c] = raw;
    s.ewma_q6[c] = m_ewma[c].update(raw, m_alpha_q8);
  }
  for (uint8_t i = 0; i < kImuCount; ++i) {
    memset(&s.imu[i], 0, sizeof s.imu[i]);
    if (m_imu[i].read(m_board, &s.imu[i])) {
      applyBias(i, &s.imu[i]);
      s.flags |= static_cast<uint8_t>(i == 0 ? kSampleImuBaseValid : kSampleImuPlatformValid);
    }
  }
  if (m_calibrationValid) s.flags |= kSampleImuBiasApplied;

  send(writeSample(m_payload, m_bootId, m_sequence, s));

  const uint32_t elapsed = m_board.micros() - tickTime_us;
  const uint16_t elapsed16 = elapsed > 0xFFFFu ? 0xFFFFu : static_cast<uint16_t>(elapsed);
  if (elapsed16 > m_maxSampleTime_us) m_maxSampleTime_us = elapsed16;
}

void Firmware::poll() {
  int byte;
  while ((byte = m_board.rxRead()) >= 0) {
    if (m_rx.push(static_cast<uint8_t>(byte)) == PushEvent::FrameDone) handleFrame();
  }
  const uint32_t now_ms = m_board.millis();
  if (now_ms - m_lastStatus_ms >= kStatusPeriod_ms) {
    m_lastStatus_ms = now_ms;
    for (uint8_t i = 0; i < kImuCount; ++i) {
      if (!m_imu[i].present()) m_imu[i].begin(m_board);
    }
    sendStatus();
  }
}

void Firmware::loadCalibration() {
  uint8_t block[kCalibrationBlockBytes];
  for (uint16_t i = 0; i < kCalibrationBlockBytes; ++i) {
    block[i] = m_board.eepromRead(static_cast<uint16_t>(kEepromCalibrationAddress + i));
  }
  CalibrationBlock c;
  m_calibrationValid = decodeCalibrationBlock(block, &c) == CalibrationCheck::Ok;
  if (m_calibrationValid) {
    m_calibration = c;
  } else {
    memset(&m_calibration, 0, sizeof m_calibration);
  }
}

void Firmware::handleFrame() {
  if (m_rx.status() != FrameStatus::Ok) {
    ++m_rxBadFrames;
    return;
  }
  const CommandResult parsed = parseCommand(m_rx.payload(), m_rx.payloadSize(), &m_command);
  if (parsed != CommandResult::Ok) {
    ++m_rxBadFrames;
    if (m_rx.payloadSize() >= kCommandHeaderBytes) reply(m_command, parsed);
    return;
  }
  handleCommand(m_command);
}

void Firmware::handleCommand(const CommandPayload& c) {
  switch (c.command) {
    case Command::Identify:
      sendIdentify(c.token);
      return;
    case Command::StartStreaming:
      if (!m_streaming) {
        for (uint8_t i = 0; i < kChannelCount; ++i) m_ewma[i].reset();
      }
      m_streaming = true;
      reply(c, CommandResult::Ok);
      return;
    case Command::StopStreaming:
      m_streaming = false;
      reply(c, CommandResult::Ok);
      return;
    case Command::SetRate:
      if (c.value < kMinRate_hz || c.value > kMaxRate_hz) {
        reply(c, CommandResult::BadArgument);
        return;
      }
      m_rate_hz = c.value;
      m_board.setSampleRate(m_rate_hz);
      reply(c, CommandResult::Ok);
      return;
    case Command::SetFilterAlpha:
      if (c.value < kAlphaQ8Min || c.value > kAlphaQ8Max) {
        reply(c, CommandResult::BadArgument);
        return;
      }
      m_alpha_q8 = c.value;
      reply(c, CommandResult::Ok);
      return;
    case Command::ReadCalibration:
      sendCalibration(c.token);
      return;
    case Command::WriteCalibration:
      reply(c, storeCalibration(c.calibration));
      return;
    case Command::GetStatus:
      sendStatus();
      return;
  }
  reply(c, CommandResult::UnknownCommand);
}

void Firmware::reply(const CommandPayload& c, CommandResult result) {
  ReplyPayload r;
  r.token = c.token;
  r.command = c.command;
  r.result = result;
  send(writeReply(m_payload, m_bootId, m_sequence, r));
}

CommandResult Firmware::storeCalibration(const uint8_t* block) {
  CalibrationBlock c;
  if (decodeCalibrationBlock(block, &c) != CalibrationCheck::Ok) {
    return CommandResult::BadCalibration;
  }
  for (uint16_t i = 0; i < kCalibrationBlockBytes; ++i) {
    m_board.eepromWrite(static_cast<uint16_t>(kEepromCalibrationAddress + i), block[i]);
  }
  for (uint16_t i = 0; i < kCalibrationBlockBytes; ++i) {
    if (m_board.eepromRead(static_cast<uint16_t>(kEepromCalibrationAddress + i)) != block[i]) {
      loadCalibration();
      return CommandResult::EepromError;
    }
  }
  loadCalibration();
  return CommandResult::Ok;
}

void Firmware::sendStatus() {
  StatusPayload s;
  s.uptime_ms = m_board.millis();
  s.txOverflowFrames = m_txOverflowFrames;
  s.droppedSamples = m_droppedSamples;
  s.rxBadFrames = m_rxBadFrames;
  s.battery_mV = m_board.readBattery_mV();
  s.rate_hz = m_rate_hz;
  s.alpha_q8 = m_alpha_q8;
  s.maxSampleTime_us = m_maxSampleTime_us;
  s.flags = 0;
  if (m_streaming) s.flags |= kStatusStreaming;
  if (m_imu[0].present()) s.flags |= kStatusImuBasePresent;
  if (m_imu[1].present()) s.flags |= kStatusImuPlatformPresent;
  if (m_calibrationValid) s.flags |= kStatusCalibrationValid;
  if (s.battery_mV != kBatteryNotWired_mV) s.flags |= kStatusBatteryWired;
  m_maxSampleTime_us = 0;
  send(writeStatus(m_payload, m_bootId, m_sequence, s));
}

void Firmware::sendIdentify(uint8_t token) {
  IdentifyPayload id;
  id.token = token;
  id.protocolVersion = kProtocolVersion;
  id.firmwareVersion[0] = kFirmwareVersionMajor;
  id.firmwareVersion[1] = kFirmwareVersionMinor;
  id.firmwareVersion[2] = kFirmwareVersionPatch;
  id.deviceSerial = m_calibrationValid ? m_calibration.deviceSerial : 0;
  id.channelCount = kChannelCount;
  id.imuCount = kImuCount;
  id.adcBits = kAdcBits;
  id.maxRate_hz = kMaxRate_hz;
  send(writeIdentify(m_payload, m_bootId, m_sequence, id));
}

void Firmware::sendCalibration(uint8_t token) {
  CalibrationPayload p;
  p.token = token;
  p.valid = m_calibrationValid ? 1 : 0;
  for (uint16_t i = 0; i < kCalibrationBlockBytes; ++i) {
    p.block[i] = m_board.eepromRead(static_cast<uint16_t>(kEepromCalibrationAddress + i));
  }
  send(writeCalibration(m_payload, m_bootId, m_sequence, p));
}

void Firmware::send(size_t n) {
  ++m_sequence;
  const size_t wire = sealFrame(m_payload, n, m_wire, sizeof m_wire);
  if (wire == 0) return;
  if (m_board.txFree() < wire) {
    ++m_txOverflowFrames;
    return;
  }
  m_board.txWrite(m_wire, wire);
}

void Firmware::applyBias(uint8_t imu, ImuReading* r) const {
  if (!m_calibrationValid) return;
  for (uint8_t a = 0; a < 3; ++a) {
    r->accel[a] = saturatingSubtract(r->accel[a], m_calibration.imuBias[imu].accel[a]);
    r->gyro[a] = saturatingSubtract(r->gyro[a], m_calibration.imuBias[imu].gyro[a]);
  }
}

}  // namespace firmware
}  // namespace turmell
