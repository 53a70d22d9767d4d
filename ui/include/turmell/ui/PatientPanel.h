#pragma once

#include <QModelIndex>
#include <QWidget>

QT_BEGIN_NAMESPACE
class QAbstractItemModel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;
class QListView;
QT_END_NAMESPACE

namespace turmell::ui {

// The side panel: patients (searched by name or identifier over every column of the model) and
// the sessions of the selected patient. It works on any item model; app/ hands it the records'
// models.
class PatientPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PatientPanel(QWidget* parent = nullptr);

  void setPatientsModel(QAbstractItemModel* model);
  void setSessionsModel(QAbstractItemModel* model);

  // The filter as the user typed it, and the number of patients it leaves.
  void setSearchText(const QString& text);
  int visiblePatients() const;
  // Selects the patient at `sourceRow` of the patients model.
  void selectPatientRow(int sourceRow);
  void selectSessionRow(int row);

  QLineEdit* searchField() const { return m_search; }
  QTableView* patientsView() const { return m_patients; }
  QListView* sessionsView() const { return m_sessions; }

 signals:
  // Index into the patients / sessions model given to the panel (not the filter).
  void patientSelected(const QModelIndex& index);
  void sessionSelected(const QModelIndex& index);
  void newPatientRequested();
  void newSessionRequested();

 private:
  QLineEdit* m_search = nullptr;
  QSortFilterProxyModel* m_filter = nullptr;
  QTableView* m_patients = nullptr;
  QListView* m_sessions = nullptr;
  QPushButton* m_newPatient = nullptr;
  QPushButton* m_newSession = nullptr;
};

}  // namespace turmell::ui
