// `terrace report LOG|CAMPAIGN_DIR -o report.html [--pdf]`: flags, files and
// the PDF printer only; the pages are built by report/.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "campaign/campaign.hpp"
#include "cli/commands.hpp"
#include "logs/log_file.hpp"
#include "process/child_process.hpp"
#include "report/campaign_report.hpp"
#include "report/log_report.hpp"
#include "run/run.hpp"

namespace terrace {
namespace fs = std::filesystem;
namespace {

int fail(const std::string& what, int code) {
  std::cerr << "terrace report: " << what << "\n";
  return code;
}

std::string findChromium() {
  const char* env = std::getenv("TERRACE_CHROMIUM");
  if (env && *env) return env;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (const char* name : {"chromium", "chromium-browser", "google-chrome", "google-chrome-stable"}) {
    std::size_t start = 0;
    while (start <= dirs.size()) {
      const std::size_t end = std::min(dirs.find(':', start), dirs.size());
      const fs::path p = fs::path(dirs.substr(start, end - start)) / name;
      if (::access(p.c_str(), X_OK) == 0) return p.string();
      start = end + 1;
    }
  }
  return "";
}

// Headless Chromium prints the page (its own process; no network: the page fetches nothing).
int printPdf(const std::string& html, const std::string& pdf) {
  const std::string chromium = findChromium();
  if (chromium.empty()) return fail("--pdf needs headless Chromium (apt-get install chromium, or set TERRACE_CHROMIUM)", kExitInternal);
  const std::string url = "file://" + fs::absolute(html).string();
  const std::string profile = (fs::temp_directory_path() / ("terrace-chromium-" + std::to_string(getpid()))).string();
  const std::vector<std::string> args = {chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                         "--user-data-dir=" + profile, "--no-pdf-header-footer", "--print-to-pdf=" + pdf, url};
  RunChildOptions ro;
  ro.output = "/dev/null";
  ro.timeout_s = 300;  // a Chromium that hangs is an environment failure, not a hung report
  const ChildResult r = runChild(args, ro);
  std::error_code ec;
  fs::remove_all(profile, ec);
  if (r.code != 0 || !fs::exists(pdf) || fs::file_size(pdf) == 0)
    return fail(chromium + " could not print " + html + " to " + pdf + " (" + r.describe() + ")", kExitInternal);
  return kExitOk;
}

}  // namespace

int reportCommand(const ReportCommandOptions& o) {
  if (o.output.empty()) return fail("give the report's path with -o FILE", kExitBadInput);
  std::string requirements = o.requirements;
  if (requirements.empty() && !fs::is_directory(o.input) && fs::exists("scenarios/requirements.yaml"))
    requirements = "scenarios/requirements.yaml";
  std::string html;
  std::vector<std::string> notes;
  std::string summary;
  int rc = kExitOk;
  try {
    if (fs::is_directory(o.input)) {
      CampaignReportOptions co;
      co.output = o.output;
      co.case_options.images = o.images;
      co.case_options.requirements = o.requirements;
      const CampaignReport r = campaignReport(o.input, co);
      for (const auto& [path, page] : r.case_reports) {
        fs::create_directories(fs::path(path).parent_path());
        writeFileAtomically(path, page);
      }
      html = r.html;
      notes = r.notes;
      summary = std::to_string(r.passed) + " of " + std::to_string(r.cases) + " cases pass; " + std::to_string(r.case_reports.size()) +
                " case reports";
    } else {
      std::unique_ptr<LogFile> log;
      try {
        log = LogFile::load(o.input);
      } catch (const std::exception& e) {
        return fail(e.what(), kExitBadLog);
      }
      // A log whose bytes disagree with its hash chain is not evidence: no report. A truncated
      // one (a killed run) is still worth looking at: its report is written, and the exit says so.
      const LogStatus st = log->problem().status;
      if (st == LogStatus::Corrupt || st == LogStatus::UnsupportedVersion) return fail(log->problem().describe(o.input), kExitBadLog);
      if (st == LogStatus::Truncated) rc = kExitBadLog;
      LogReportOptions lo;
      lo.requirements = requirements;
      lo.images = o.images;
      const LogReport r = logReport(*log, lo);
      html = r.html;
      notes = r.notes;
      summary = std::string("verdict ") + (r.passed ? "PASS" : "FAIL") + (requirements.empty() ? "" : " (criteria and " + requirements + ")");
    }
  } catch (const ScenarioError& e) {
    return fail(e.what(), kExitBadInput);
  } catch (const ResultsError& e) {
    return fail(e.what(), kExitBadLog);  // the campaign's own output is broken, as `terrace campaign` says too
  } catch (const std::exception& e) {
    return fail(e.what(), kExitBadInput);
  }
  try {
    writeFileAtomically(o.output, html);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitBadInput);
  }
  for (const auto& n : notes) std::cerr << "terrace report: note: " << n << "\n";
  std::cout << "report: " << o.output << " (" << summary << ")\n";
  if (o.pdf) {
    fs::path pdf = o.output;
    pdf.replace_extension(".pdf");
    if (const int pdf_rc = printPdf(o.output, pdf.string()); pdf_rc != kExitOk) return pdf_rc;
    std::cout << "pdf: " << pdf.string() << "\n";
  }
  return rc;
}

}  // namespace terrace
