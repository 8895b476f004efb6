// The robot interface: a local TCP server that sends the scan targets of every stable joint set to
// the connected robot controllers as JSON lines (one UTF-8 JSON object per line, '\n'-terminated;
// the messages are built in core, stereo/stereo_json.h, and documented in the README). A client
// gets the hello message on connection, then one "targets" message per published joint set with a
// sequence number that counts up from 1 for as long as the server runs. What clients send is read
// and ignored. Off until start() is called; the application binds it to 127.0.0.1 unless the
// settings name another address.
#pragma once

#include <Eigen/Core>
#include <QHostAddress>
#include <QList>
#include <QObject>
#include <QTcpServer>
#include <cstdint>

#include "stereo/scan_target.h"
#include "stereo/stereo_result.h"

class QTcpSocket;

namespace fj::ui {

class TargetPublisher : public QObject {
  Q_OBJECT
 public:
  static constexpr quint16 kDefaultPort = 47800;
  // A client that has not read this many bytes is too slow and is disconnected.
  static constexpr qint64 kMaxPendingBytes = 4 * 1024 * 1024;

  explicit TargetPublisher(QObject* parent = nullptr);
  ~TargetPublisher() override;

  // Listens on `address`:`port` (0 picks a free port). Returns false, with errorString() naming the
  // address and the reason, when the port is taken or the address is not local to this machine.
  bool start(const QHostAddress& address = QHostAddress(QHostAddress::LocalHost),
             quint16 port = kDefaultPort);
  void stop();  // closes the server and every client connection
  bool isListening() const { return server_.isListening(); }
  QHostAddress address() const { return server_.serverAddress(); }
  quint16 port() const { return server_.serverPort(); }
  QString errorString() const { return error_; }
  int clientCount() const { return static_cast<int>(clients_.size()); }

  // Sends one targets message to every client, stamped with the current UTC time and the next
  // sequence number, which it returns; returns 0 and sends nothing when not listening.
  // `table_to_robot`: the calibration's transform (table mm to robot base mm); `source_frame`: the
  // index of the frame pair the joint set comes from.
  std::uint64_t publish(const core::StereoResult& result, const Eigen::Matrix4d& table_to_robot,
                        std::int64_t source_frame, const core::TargetOptions& options = {});
  std::uint64_t lastSequence() const { return sequence_; }

 signals:
  void clientsChanged(int count);

 private:
  void onNewConnection();
  void send(QTcpSocket* client, const QByteArray& line);
  void drop(QTcpSocket* client);

  QTcpServer server_;
  QList<QTcpSocket*> clients_;
  std::uint64_t sequence_ = 0;
  QString error_;
};

}  // namespace fj::ui
