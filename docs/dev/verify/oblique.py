import sys; sys.path.insert(0,'/tmp/verify')
from engine import *
model=sys.argv[1]
N=[None,None]
s=Sim(Y=[None,1.e7],nu=[None,0.3],E=[None,[None,0.6]],MU=[None,[None,0.4]],RMU=[None,[None,0.05]],rolling=model,wall=0.0,g=-9.81,dt=5.0e-6)
s.add(1,(-0.05,0.0,0.006),0.008,2500,v=(0.5,0,-0.5),w=(0,20.0,0))
s.add(1,(0.02,-0.002,0.08),0.008,2500,v=(0.6,0,0))
s.add(1,(0.04,0.002,0.08),0.008,2500,v=(-0.6,0,0))
s.setup()
ref=read_dump(f'/work/shared/regression/oblique_rolling_{model}/dump.oblique_rolling_{model}.hp')
def state(i): return list(s.x[i])+list(s.v[i])+list(s.w[i])
res={}
def cmp(step):
    out=[]
    for i in range(3):
        a=state(i); b=ref[(step,i+1)]
        out.append(max((abs(a[k]-b[k])/abs(b[k]) if b[k]!=0 else abs(a[k])) for k in range(9)))
    return max(out)
mx_pre=0; first=None; traj=[]
for n in range(1,40001):
    s.step()
    if n%100==0:
        e=cmp(n); traj.append((n,e))
        if n<=24000: mx_pre=max(mx_pre,e)
        if e>1e-12 and first is None: first=n
print(model,'max rel err steps<=24000:',mx_pre,' first step with err>1e-12:',first,' final err:',traj[-1], 'builds',s.nbuild)
for n,e in traj[::40]: print(n,e)
