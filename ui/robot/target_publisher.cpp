#include "robot/target_publisher.h"

#include <QDateTime>
#include <QTcpSocket>

#include "stereo/stereo_json.h"

namespace fj::ui {

TargetPublisher::TargetPublisher(QObject* parent) : QObject(parent) {
  connect(&server_, &QTcpServer::newConnection, this, &TargetPublisher::onNewConnection);
}

TargetPublisher::~TargetPublisher() {
  stop();
}

bool TargetPublisher::start(const QHostAddress& address, quint16 port) {
  stop();
  error_.clear();
  if (address.isNull()) {
    error_ = tr("The robot interface address is not a valid IP address.");
    return false;
  }
  if (!server_.listen(address, port)) {
    error_ = tr("Cannot listen for the robot on %1 port %2: %3")
                 .arg(address.toString())
                 .arg(port)
                 .arg(server_.errorString());
    return false;
  }
  sequence_ = 0;
  return true;
}

void TargetPublisher::stop() {
  server_.close();
  const QList<QTcpSocket*> clients = clients_;
  clients_.clear();
  for (QTcpSocket* c : clients) {
    c->disconnect(this);
    c->abort();
    c->deleteLater();
  }
  if (!clients.isEmpty()) emit clientsChanged(0);
}

void TargetPublisher::onNewConnection() {
  while (QTcpSocket* client = server_.nextPendingConnection()) {
    clients_.push_back(client);
    connect(client, &QTcpSocket::readyRead, client, [client] { client->readAll(); });
    connect(client, &QTcpSocket::disconnected, this, [this, client] { drop(client); });
    send(client, QByteArray::fromStdString(core::robotHelloMessage()) + '\n');
    emit clientsChanged(clientCount());
  }
}

void TargetPublisher::send(QTcpSocket* client, const QByteArray& line) {
  if (client->bytesToWrite() + line.size() > kMaxPendingBytes) {
    client->abort();  // emits disconnected(): drop()
    return;
  }
  client->write(line);
  client->flush();  // as much as the socket takes now, without waiting for the event loop
}

void TargetPublisher::drop(QTcpSocket* client) {
  if (!clients_.removeOne(client)) return;
  client->deleteLater();
  emit clientsChanged(clientCount());
}

std::uint64_t TargetPublisher::publish(const core::StereoResult& result,
                                       const Eigen::Matrix4d& table_to_robot,
                                       std::int64_t source_frame,
                                       const core::TargetOptions& options) {
  if (!server_.isListening()) return 0;
  ++sequence_;
  const QByteArray line = QByteArray::fromStdString(core::robotTargetsMessage(
                              result, table_to_robot, sequence_,
                              QDateTime::currentMSecsSinceEpoch(), source_frame, options)) +
                          '\n';
  const QList<QTcpSocket*> clients = clients_;  // send() may drop a slow client
  for (QTcpSocket* c : clients) send(c, line);
  return sequence_;
}

}  // namespace fj::ui
