#include "report/page.hpp"

#include "report/svg.hpp"

namespace terrace {
namespace {

const char* kStyle = R"CSS(
body{font:14px/1.45 "DejaVu Sans",Helvetica,Arial,sans-serif;color:#1d232b;margin:0;background:#f6f7f9}
main{max-width:1000px;margin:0 auto;padding:18px 22px 60px;background:#fff;box-shadow:0 0 8px #0002}
h1{font-size:22px;margin:6px 0 2px}h2{font-size:17px;margin:26px 0 8px;border-bottom:1px solid #d8dde3;padding-bottom:3px}
.sub{color:#5a6470}table{border-collapse:collapse;margin:6px 0 10px;font-size:13px}
td,th{border:1px solid #d8dde3;padding:3px 7px;text-align:left;vertical-align:top}th{background:#eef1f4}
td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
table{max-width:100%}td.detail{overflow-wrap:anywhere}svg.plot,svg.timeline,svg.map{max-width:100%;height:auto}
.pass{color:#11703a;font-weight:bold}.fail{color:#b3261e;font-weight:bold}.na{color:#7a828c}
code,pre{font:12px "DejaVu Sans Mono",monospace;background:#f1f3f5;padding:1px 4px;border-radius:3px}
pre{padding:8px;overflow-x:auto;white-space:pre-wrap}
svg text{font:11px "DejaVu Sans",sans-serif;fill:#333}svg .title{font-weight:bold;font-size:12px}
svg .grid{stroke:#e3e7eb;stroke-width:1}svg .frame{fill:none;stroke:#9aa3ad}
svg .marker{stroke:#6c4ab6;stroke-width:1;stroke-dasharray:3,3}svg .cursor{stroke:#000;stroke-width:0.7}
svg .inbar{fill:#fff;font-size:10.5px}svg .scale{fill:#fff;font-size:11px}
.figs{display:flex;flex-wrap:wrap;gap:10px}.figs figure{margin:0}figcaption{font-size:12px;color:#4a545f;max-width:480px}
#readout{position:fixed;right:12px;bottom:12px;background:#1d232bdd;color:#fff;padding:3px 8px;border-radius:4px;font-size:12px;display:none}
td.req{min-width:300px;max-width:420px;overflow-wrap:normal}td.req div{font-size:11.5px;color:#4a545f}
.bar{display:inline-block;height:10px;background:#3b7dd8;vertical-align:middle}
)CSS";

// A cursor shared by every time axis: hovering one plot shows the same instant on all.
const char* kScript = R"JS(
(function(){
  var plots=document.querySelectorAll('svg.plot,svg.timeline');
  var readout=document.getElementById('readout');
  function show(t){
    plots.forEach(function(s){
      var t0=+s.dataset.t0,t1=+s.dataset.t1,x0=+s.dataset.x0,x1=+s.dataset.x1;
      var c=s.querySelector('.cursor'); if(!c) return;
      if(t===null||t<t0||t>t1){c.setAttribute('visibility','hidden');return;}
      var x=x0+(t-t0)/(t1-t0)*(x1-x0);
      c.setAttribute('x1',x);c.setAttribute('x2',x);c.setAttribute('visibility','visible');
    });
    if(t===null){readout.style.display='none';}else{readout.style.display='block';readout.textContent='t = '+t.toFixed(3)+' s';}
  }
  plots.forEach(function(s){
    s.addEventListener('mousemove',function(e){
      var r=s.getBoundingClientRect(),vb=s.viewBox.baseVal;
      var x=(e.clientX-r.left)*vb.width/r.width;
      var t0=+s.dataset.t0,t1=+s.dataset.t1,x0=+s.dataset.x0,x1=+s.dataset.x1;
      show(x<x0||x>x1?null:t0+(x-x0)/(x1-x0)*(t1-t0));
    });
    s.addEventListener('mouseleave',function(){show(null);});
  });
  document.body.dataset.ready='1';
})();
)JS";

}  // namespace

std::string reportPage(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><meta name='viewport' content='width=device-width'>"
         "<meta name='generator' content='terrace report'><title>" +
         htmlEscape(title) + "</title><style>" + kStyle + "</style></head><body><main>\n" + body +
         "\n</main><div id='readout'></div><script>" + kScript + "</script></body></html>\n";
}

}  // namespace terrace
